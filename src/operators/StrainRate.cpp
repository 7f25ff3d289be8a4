#include "operators/StrainRate.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "neighbourSearch/PairDisplacement.hpp"
#include "operators/NeighboursWithin.hpp"
#include "operators/OperatorChecks.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps {

StrainInvariant strainInvariantFromName(const std::string& name) {
    if (name == "magnitude") {
        return StrainInvariant::magnitude;
    }
    if (name == "shear") {
        return StrainInvariant::shear;
    }
    throw Error(fmt::format("unknown strain rate '{}' (magnitude | shear)", name));
}

template <int Dim>
void strainRate(std::span<const std::type_identity_t<Vector<Dim>>> x,
                std::span<const std::type_identity_t<Vector<Dim>>> u,
                std::span<const std::uint8_t> use, const NeighbourList& list, const Kernel& kernel,
                double re, double n0, StrainInvariant invariant, std::span<double> result) {
    const char* op = "strain rate";
    detail::requireRadius(op, list, re);
    detail::requireFieldSize(op, "x", x.size(), list);
    detail::requireFieldSize(op, "u", u.size(), list);
    detail::requireFieldSize(op, "use", use.size(), list);
    detail::requireFieldSize(op, "result", result.size(), list);
    if (!(n0 > 0.0)) {
        throw Error(fmt::format("{}: n0 = {} must be positive", op, n0));
    }
    using Tensor = Eigen::Matrix<double, Dim, Dim>;
    withPairDisplacement<Dim>(list, [&](const auto& delta) {
        parallelFor(list.size(), [&](std::size_t i) {
            Tensor grad = Tensor::Zero(); // grad(a, b) = du_a/dx_b
            detail::forNeighboursWithin<Dim>(
                list, i, re, use, x, delta, [&](Index j, double r, const Vector<Dim>& rij) {
                    // eq (6) per component: (u_j - u_i) (x_j - x_i)^T w / r^2
                    grad += (kernel.weight(r, re) / (r * r)) * (u[j] - u[i]) * rij.transpose();
                });
            grad *= Dim / n0;
            const Tensor s = 0.5 * (grad + grad.transpose());
            result[i] = invariant == StrainInvariant::magnitude ? std::sqrt(2.0 * s.squaredNorm())
                                                                : std::abs(s(0, 1));
        });
    });
}

template void strainRate<2>(std::span<const Vector<2>>, std::span<const Vector<2>>,
                            std::span<const std::uint8_t>, const NeighbourList&, const Kernel&,
                            double, double, StrainInvariant, std::span<double>);
template void strainRate<3>(std::span<const Vector<3>>, std::span<const Vector<3>>,
                            std::span<const std::uint8_t>, const NeighbourList&, const Kernel&,
                            double, double, StrainInvariant, std::span<double>);

} // namespace mps
