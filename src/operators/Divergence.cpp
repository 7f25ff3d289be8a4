#include "operators/Divergence.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "neighbourSearch/PairDisplacement.hpp"
#include "operators/NeighboursWithin.hpp"
#include "operators/OperatorChecks.hpp"

#include <fmt/core.h>

namespace mps {

template <int Dim>
void divergence(std::span<const std::type_identity_t<Vector<Dim>>> x, const NeighbourList& list,
                const Kernel& kernel, double re, double n0,
                std::span<const std::type_identity_t<Vector<Dim>>> u,
                std::span<const std::uint8_t> participates, std::span<double> div) {
    const char* op = "divergence";
    detail::requireRadius(op, list, re);
    detail::requireFieldSize(op, "x", x.size(), list);
    detail::requireFieldSize(op, "u", u.size(), list);
    detail::requireFieldSize(op, "participates", participates.size(), list);
    detail::requireFieldSize(op, "div", div.size(), list);
    if (!(n0 > 0.0)) {
        throw Error(fmt::format("{}: reference number density n0 = {} must be positive", op, n0));
    }
    const double factor = Dim / n0;
    withPairDisplacement<Dim>(list, [&](const auto& delta) {
        parallelFor(list.size(), [&](std::size_t i) {
            double sum = 0.0;
            if (participates[i]) {
                detail::forNeighboursWithin<Dim>(list, i, re, participates, x, delta,
                                                 [&](Index j, double r, const Vector<Dim>& rij) {
                                                     // KO96: (u_j - u_i) . r_ij w / r^2
                                                     sum += (u[j] - u[i]).dot(rij) *
                                                            kernel.weight(r, re) / (r * r);
                                                 });
            }
            div[i] = factor * sum;
        });
    });
}

template void divergence<2>(std::span<const Vector<2>>, const NeighbourList&, const Kernel&, double,
                            double, std::span<const Vector<2>>, std::span<const std::uint8_t>,
                            std::span<double>);
template void divergence<3>(std::span<const Vector<3>>, const NeighbourList&, const Kernel&, double,
                            double, std::span<const Vector<3>>, std::span<const std::uint8_t>,
                            std::span<double>);

} // namespace mps
