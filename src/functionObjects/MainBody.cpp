#include "functionObjects/MainBody.hpp"

#include "core/Error.hpp"

#include <fmt/core.h>

namespace mps {

template <int Dim>
MainBody<Dim>::MainBody(double linkDistance) : search_(linkDistance) {
    if (!(linkDistance > 0.0)) {
        throw Error(fmt::format("MainBody: link distance {} must be > 0", linkDistance));
    }
}

template <int Dim>
Index MainBody<Dim>::root(Index i) {
    while (parent_[i] != i) {
        parent_[i] = parent_[parent_[i]]; // path halving keeps the trees shallow
        i = parent_[i];
    }
    return i;
}

template <int Dim>
const std::vector<char>& MainBody<Dim>::find(std::span<const Vector<Dim>> x) {
    const auto n = static_cast<Index>(x.size());
    member_.assign(x.size(), 0);
    if (n == 0) {
        return member_;
    }
    search_.build(x, list_);
    parent_.resize(x.size());
    for (Index i = 0; i < n; ++i) {
        parent_[i] = i;
    }
    for (Index i = 0; i < n; ++i) {
        for (Index j : list_.of(static_cast<std::size_t>(i))) {
            Index a = root(i);
            Index b = root(j);
            if (a != b) {
                // Union towards the lower index: the root of a cluster is its lowest member.
                if (b < a) {
                    std::swap(a, b);
                }
                parent_[b] = a;
            }
        }
    }
    clusterSize_.assign(x.size(), 0);
    for (Index i = 0; i < n; ++i) {
        ++clusterSize_[root(i)];
    }
    // Roots are lowest members, so scanning in index order with '>' breaks ties towards the
    // cluster with the lowest index.
    Index best = 0;
    for (Index i = 1; i < n; ++i) {
        if (clusterSize_[i] > clusterSize_[best]) {
            best = i;
        }
    }
    for (Index i = 0; i < n; ++i) {
        member_[i] = root(i) == best ? 1 : 0;
    }
    return member_;
}

template class MainBody<2>;
template class MainBody<3>;

} // namespace mps
