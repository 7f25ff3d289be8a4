#include "operators/ViscousLaplacian.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "operators/NeighboursWithin.hpp"
#include "operators/OperatorChecks.hpp"

#include <fmt/core.h>

namespace mps {

ViscosityMean viscosityMeanFromName(const std::string& name) {
    if (name == "arithmetic") {
        return ViscosityMean::arithmetic;
    }
    if (name == "harmonic") {
        return ViscosityMean::harmonic;
    }
    throw Error(fmt::format("unknown viscosity mean '{}' (arithmetic | harmonic)", name));
}

template <int Dim>
void viscousLaplacian(const Neighbourhood<Dim>& pairs, std::span<const double> nu,
                      ViscosityMean mean, std::span<const std::type_identity_t<Vector<Dim>>> u,
                      std::span<std::type_identity_t<Vector<Dim>>> result) {
    const char* op = "viscous laplacian";
    const auto& list = pairs.list();
    detail::requireFieldSize(op, "nu", nu.size(), list);
    detail::requireFieldSize(op, "u", u.size(), list);
    detail::requireFieldSize(op, "result", result.size(), list);
    const double factor = detail::laplacianFactor(pairs);
    pairs.require(Neighbourhood<Dim>::laplacian, "viscous laplacian");
    parallelFor(list.size(), [&](std::size_t i) {
        Vector<Dim> sum = Vector<Dim>::Zero();
        pairs.forLaplacianPairs(i, [&](std::size_t j, double w) {
            const double total = nu[i] + nu[j];
            const double pairNu = mean == ViscosityMean::arithmetic ? 0.5 * total
                                  : total > 0.0                     ? 2.0 * nu[i] * nu[j] / total
                                                                    : 0.0;
            sum += (pairNu * w) * (u[j] - u[i]); // eq (8) with nu_ij inside
        });
        result[i] = factor * sum;
    });
}

template void viscousLaplacian<2>(const Neighbourhood<2>&, std::span<const double>, ViscosityMean,
                                  std::span<const Vector<2>>, std::span<Vector<2>>);
template void viscousLaplacian<3>(const Neighbourhood<3>&, std::span<const double>, ViscosityMean,
                                  std::span<const Vector<3>>, std::span<Vector<3>>);

} // namespace mps
