#pragma once

#include "core/Types.hpp"
#include "operators/Neighbourhood.hpp"

#include <cstddef>
#include <cstdint>
#include <span>

namespace mps::detail {

//- The pair loop of the MPS gradient-type sums (Koshizuka & Oka 1996, eqs 6-7 of the paper):
//  visit(j, f, x_j - x_i) for each neighbour j of particle i that takes part (use[j]) and lies
//  at 0 < r < re_grad, f = w(r)/r^2 its factor (Neighbourhood::forGradientPairs), in the list's
//  order (increasing j, so every sum is deterministic). delta measures x_j - x_i as the list did
//  (PairDisplacement: the minimum image on periodic axes).
template <int Dim, class Delta, class Visit>
void forGradientPairs(const Neighbourhood<Dim>& pairs, std::size_t i,
                      std::span<const std::uint8_t> use, std::span<const Vector<Dim>> x,
                      const Delta& delta, Visit&& visit) {
    pairs.forGradientPairs(i, [&](std::size_t j, double f) { // 0 < r < re_grad
        if (use[j]) {
            visit(static_cast<Index>(j), f, delta(x[i], x[j]));
        }
    });
}

//- eq (8)'s factor 2d / (lambda n0) at re_lap.
template <int Dim>
double laplacianFactor(const Neighbourhood<Dim>& pairs) {
    const auto& lap = pairs.discretisation().laplacian();
    return 2.0 * Dim / (lap.lambda * lap.n0);
}

} // namespace mps::detail
