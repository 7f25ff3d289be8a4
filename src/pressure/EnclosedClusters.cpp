#include "pressure/EnclosedClusters.hpp"

#include "core/Error.hpp"

#include <fmt/core.h>

namespace mps {

std::size_t EnclosedClusters::find(const SparseMatrix& A,
                                   std::span<const std::uint8_t> touchesSurface) {
    const auto m = static_cast<std::size_t>(A.rows());
    if (touchesSurface.size() != m || A.cols() != A.rows() || !A.isCompressed()) {
        throw Error(fmt::format("enclosed clusters: {} flags for a {} x {} matrix (compressed "
                                "square matrix required)",
                                touchesSurface.size(), A.rows(), A.cols()));
    }
    const Index* outer = A.outerIndexPtr();
    const Index* inner = A.innerIndexPtr();
    const double* values = A.valuePtr();

    component_.assign(m, -1);
    bounded_.clear();
    Index components = 0;
    for (std::size_t seed = 0; seed < m; ++seed) {
        if (component_[seed] >= 0) {
            continue;
        }
        const Index id = components++;
        std::uint8_t bounded = 0;
        component_[seed] = id;
        stack_.clear();
        stack_.push_back(static_cast<Index>(seed));
        while (!stack_.empty()) {
            const Index k = stack_.back();
            stack_.pop_back();
            bounded |= touchesSurface[static_cast<std::size_t>(k)];
            for (Index p = outer[k]; p < outer[k + 1]; ++p) {
                const Index j = inner[p];
                if (j != k && values[p] != 0.0 && component_[static_cast<std::size_t>(j)] < 0) {
                    component_[static_cast<std::size_t>(j)] = id;
                    stack_.push_back(j);
                }
            }
        }
        bounded_.push_back(bounded);
    }

    relabel_.resize(static_cast<std::size_t>(components));
    count_ = 0;
    for (std::size_t c = 0; c < relabel_.size(); ++c) {
        relabel_[c] = bounded_[c] ? -1 : static_cast<Index>(count_++);
    }
    clusterOf_.resize(m);
    members_ = 0;
    for (std::size_t k = 0; k < m; ++k) {
        clusterOf_[k] = relabel_[static_cast<std::size_t>(component_[k])];
        members_ += clusterOf_[k] >= 0;
    }
    return count_;
}

} // namespace mps
