#pragma once

#include "core/Parallel.hpp"
#include "core/Types.hpp"
#include "kernels/Kernel.hpp"
#include "neighbourSearch/NeighbourList.hpp"
#include "neighbourSearch/PairDisplacement.hpp"
#include "operators/NeighboursWithin.hpp"
#include "operators/OperatorChecks.hpp"

#include <cstdint>
#include <span>

namespace mps::detail {

//- The loop shared by every gradient scheme:
//    grad_i = (d/n0) sum_{j != i, participating, 0 < r < re} c(i, j) (x_j - x_i) w(r) / r^2
//  for participating i, zero for the others. Each i writes only grad[i].
template <int Dim, class PairCoefficient>
void gradientSum(const char* op, std::span<const Vector<Dim>> x, const NeighbourList& list,
                 const Kernel& kernel, double re, double n0, std::span<const double> phi,
                 std::span<const std::uint8_t> participates, std::span<Vector<Dim>> grad,
                 PairCoefficient coefficient) {
    requireRadius(op, list, re);
    requireFieldSize(op, "x", x.size(), list);
    requireFieldSize(op, "phi", phi.size(), list);
    requireFieldSize(op, "participates", participates.size(), list);
    requireFieldSize(op, "grad", grad.size(), list);
    if (!(n0 > 0.0)) {
        throw Error(fmt::format("{}: reference number density n0 = {} must be positive", op, n0));
    }
    const double factor = Dim / n0;
    withPairDisplacement<Dim>(list, [&](const auto& delta) {
        parallelFor(list.size(), [&](std::size_t i) {
            Vector<Dim> sum = Vector<Dim>::Zero();
            if (participates[i]) {
                forNeighboursWithin<Dim>(
                    list, i, re, participates, x, delta,
                    [&](Index j, double r, const Vector<Dim>& rij) {
                        sum += (coefficient(i, j) * kernel.weight(r, re) / (r * r)) * rij;
                    });
            }
            grad[i] = factor * sum;
        });
    });
}

} // namespace mps::detail
