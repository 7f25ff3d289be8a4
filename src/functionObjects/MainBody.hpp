#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/NeighbourList.hpp"
#include "neighbourSearch/NeighbourSearch.hpp"

#include <span>
#include <vector>

namespace mps {

//- The main body of a cloud of points: its largest cluster, where two points belong to the same
//  cluster when a chain of points joins them with every link shorter than `linkDistance`
//  (single-linkage clustering). Used to tell the continuous water from detached droplets.
//
//  Ties in size go to the cluster holding the lowest point index, so the answer is
//  deterministic. Cost: one neighbour search for linkDistance plus a union-find pass, O(N).
template <int Dim>
class MainBody {
public:
    explicit MainBody(double linkDistance);

    double linkDistance() const { return search_.radius(); }

    //- member[i] is true when point i belongs to the largest cluster (all false when x is
    //  empty). The returned reference is valid until the next call.
    const std::vector<char>& find(std::span<const Vector<Dim>> x);

private:
    Index root(Index i);

    NeighbourSearch<Dim> search_;
    NeighbourList list_;
    std::vector<Index> parent_;
    std::vector<Index> clusterSize_;
    std::vector<char> member_;
};

} // namespace mps
