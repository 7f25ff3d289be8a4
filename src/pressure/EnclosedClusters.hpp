#pragma once

#include "core/Types.hpp"
#include "linearSolvers/SparseMatrix.hpp"

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace mps {

//- Connected clusters of pressure unknowns that no free-surface particle bounds.
//
//  With alpha_c = 0 the pressure matrix restricted to such a cluster is a pure graph Laplacian:
//  its rows sum to zero, so it is singular (pressure fixed up to a constant) and a solve with a
//  right-hand side that does not sum to zero over the cluster has no solution. Typical cases: a
//  closed box full of fluid; a wall particle that sees no fluid and no free surface.
//
//  The clusters are the connected components of the graph of A's off-diagonal entries
//  (unknowns i, j coupled when A_ij != 0; A symmetric), found by union-find (Tarjan 1975) over
//  the lower triangle, read in row order: in parallel inside fixed blocks of rows, then over the
//  couplings between blocks. About O(unknowns + nnz) per call, work arrays kept between calls.
//  Clusters are numbered in increasing order of their smallest unknown, whatever the thread count.
class EnclosedClusters {
public:
    //- touchesSurface[k] = 1 if unknown k has a free-surface neighbour. Returns the number of
    //  clusters none of whose unknowns touches the surface.
    std::size_t find(const SparseMatrix& A, std::span<const std::uint8_t> touchesSurface);

    std::size_t count() const { return count_; }
    //- Per unknown: the id in [0, count()) of its enclosed cluster, or -1.
    std::span<const Index> clusterOf() const { return clusterOf_; }
    //- Number of unknowns in enclosed clusters.
    std::size_t members() const { return members_; }

private:
    std::vector<Index> parent_;         // per unknown: union-find parent, then component root
    std::vector<std::uint8_t> bounded_; // per root: touches the surface
    std::vector<Index> relabel_;        // per root: enclosed id or -1
    std::vector<std::vector<std::pair<Index, Index>>> crossings_; // per block: (row, earlier j)
    std::vector<Index> clusterOf_;
    std::size_t count_ = 0;
    std::size_t members_ = 0;
};

} // namespace mps
