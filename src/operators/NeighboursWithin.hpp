#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/NeighbourList.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace mps::detail {

//- The pair loop of the MPS sums (Koshizuka & Oka 1996, eqs 4-6 of the seed): visit(j, r, x_j -
//  x_i) for each neighbour j of particle i that takes part (use[j]) and lies at 0 < r < re, in
//  the list's order (increasing j, so every sum is deterministic). delta measures x_j - x_i as
//  the list did (PairDisplacement: the minimum image on periodic axes).
template <int Dim, class Delta, class Visit>
void forNeighboursWithin(const NeighbourList& list, std::size_t i, double re,
                         std::span<const std::uint8_t> use, std::span<const Vector<Dim>> x,
                         const Delta& delta, Visit&& visit) {
    const auto neighbours = list.of(i);
    const auto distances = list.distancesOf(i);
    for (std::size_t k = 0; k < neighbours.size(); ++k) {
        const Index j = neighbours[k];
        const double r = distances[k];
        if (!use[j] || !(r > 0.0) || r >= re) {
            continue;
        }
        visit(j, r, delta(x[i], x[j]));
    }
}

} // namespace mps::detail
