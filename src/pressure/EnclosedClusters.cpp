#include "pressure/EnclosedClusters.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace mps {

namespace {

// Rows per block of the parallel union-find (the result does not depend on it: a component is
// known by its smallest row).
constexpr std::size_t blockRows = 4096;

//- The root of row l (path halving).
Index rootOf(std::vector<Index>& parent, Index l) {
    while (parent[static_cast<std::size_t>(l)] != l) {
        const auto u = static_cast<std::size_t>(l);
        parent[u] = parent[static_cast<std::size_t>(parent[u])];
        l = parent[u];
    }
    return l;
}

//- Join the components of rows a and b; the smaller root becomes the root of both.
void unite(std::vector<Index>& parent, Index a, Index b) {
    const Index ra = rootOf(parent, a);
    const Index rb = rootOf(parent, b);
    if (ra != rb) {
        parent[static_cast<std::size_t>(std::max(ra, rb))] = std::min(ra, rb);
    }
}

} // namespace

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
    const std::size_t blocks = (m + blockRows - 1) / blockRows;

    // 1. Per block of rows, in parallel: union-find over the couplings inside the block, the
    //    smaller row the root, rows in increasing order and only couplings to earlier rows (A is
    //    symmetric), so the matrix is read once, in order. Every parent is then a smaller row.
    //    Couplings to earlier blocks are kept for step 2.
    parent_.resize(m);
    if (crossings_.size() < blocks) {
        crossings_.resize(blocks);
    }
    parallelForBlocks(blocks, [&](std::size_t b) {
        const auto begin = static_cast<Index>(b * blockRows);
        const auto end = static_cast<Index>(std::min(m, (b + 1) * blockRows));
        std::vector<std::pair<Index, Index>>& crossing = crossings_[b];
        crossing.clear();
        for (Index k = begin; k < end; ++k) {
            parent_[static_cast<std::size_t>(k)] = k;
            for (Index p = outer[k]; p < outer[k + 1]; ++p) {
                const Index j = inner[p];
                if (j >= k || values[p] == 0.0) {
                    continue;
                }
                if (j < begin) {
                    crossing.emplace_back(k, j);
                } else {
                    unite(parent_, k, j);
                }
            }
        }
    });

    // 2. The couplings across blocks, then every row points at its component's smallest row: the
    //    parents are smaller rows, so one pass in increasing order flattens the forest.
    for (std::size_t b = 0; b < blocks; ++b) {
        for (const auto& [k, j] : crossings_[b]) {
            unite(parent_, k, j);
        }
    }
    for (std::size_t l = 0; l < m; ++l) {
        parent_[l] = parent_[static_cast<std::size_t>(parent_[l])];
    }

    // 3. A component is bounded if one of its unknowns touches the surface; the enclosed ones
    //    are numbered in increasing order of their smallest row (their root).
    bounded_.assign(m, 0);
    for (std::size_t k = 0; k < m; ++k) {
        bounded_[static_cast<std::size_t>(parent_[k])] |= touchesSurface[k];
    }
    relabel_.assign(m, -1);
    count_ = 0;
    for (std::size_t k = 0; k < m; ++k) {
        if (parent_[k] == static_cast<Index>(k) && !bounded_[k]) {
            relabel_[k] = static_cast<Index>(count_++);
        }
    }
    clusterOf_.resize(m);
    parallelFor(
        m, [&](std::size_t k) { clusterOf_[k] = relabel_[static_cast<std::size_t>(parent_[k])]; });
    members_ = 0;
    if (count_ > 0) {
        for (std::size_t k = 0; k < m; ++k) {
            members_ += clusterOf_[k] >= 0;
        }
    }
    return count_;
}

} // namespace mps
