#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/Periodicity.hpp"

#include <cstddef>
#include <span>
#include <vector>

namespace mps {

//- Neighbours of every particle in compressed sparse row form, built once per step for the
//  largest effective radius and shared by every operator (no operator searches again).
//
//  The neighbours of particle i are neighbours[offsets[i] .. offsets[i+1]), excluding i itself,
//  with the matching pair distances |x_j - x_i| in distances[] (cached so operators do not
//  recompute them). Within a row, neighbours are in increasing index order, which makes every
//  sum over them deterministic.
//
//  Across periodic axes (`periodicity`, none by default) the distances are those of the minimum
//  image: operators take x_j - x_i from withPairDisplacement (PairDisplacement.hpp), never as
//  x[j] - x[i], so that the vector agrees with the distance.
struct NeighbourList {
    double radius = 0.0;              // search radius the list was built for
    Periodicity periodicity;          // how the distances were measured
    std::vector<std::size_t> offsets; // size N+1
    std::vector<Index> neighbours;    // size offsets[N]
    std::vector<double> distances;    // size offsets[N]

    std::size_t size() const { return offsets.empty() ? 0 : offsets.size() - 1; }
    std::size_t pairCount() const { return neighbours.size(); }

    std::span<const Index> of(std::size_t i) const {
        return {neighbours.data() + offsets[i], offsets[i + 1] - offsets[i]};
    }
    std::span<const double> distancesOf(std::size_t i) const {
        return {distances.data() + offsets[i], offsets[i + 1] - offsets[i]};
    }
};

} // namespace mps
