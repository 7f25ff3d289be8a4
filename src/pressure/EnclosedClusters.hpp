#pragma once

#include "core/Types.hpp"
#include "linearSolvers/SparseMatrix.hpp"

#include <cstdint>
#include <span>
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
//  (unknowns i, j coupled when A_ij != 0), found by a depth-first flood fill: O(unknowns + nnz)
//  per call, work arrays kept between calls.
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
    std::vector<Index> component_;      // per unknown: connected component id
    std::vector<std::uint8_t> bounded_; // per component: touches the surface
    std::vector<Index> relabel_;        // per component: enclosed id or -1
    std::vector<Index> stack_;
    std::vector<Index> clusterOf_;
    std::size_t count_ = 0;
    std::size_t members_ = 0;
};

} // namespace mps
