#include "operators/MinimumPressureGradient.hpp"

#include "operators/GradientSum.hpp"
#include "operators/LocalMinimum.hpp"

#include <vector>

namespace mps {

template <int Dim>
void MinimumPressureGradient<Dim>::apply(std::span<const Vector<Dim>> x, const NeighbourList& list,
                                         const Kernel& kernel, double re, double n0,
                                         std::span<const double> phi,
                                         std::span<const std::uint8_t> participates,
                                         std::span<Vector<Dim>> grad) const {
    phiMin_.resize(phi.size());
    localMinimum(list, re, phi, participates, phiMin_);
    const std::span<const double> m(phiMin_);
    // Koshizuka, Nobe & Oka 1998: phi_j - min phi
    detail::gradientSum<Dim>("minimumPressure gradient", x, list, kernel, re, n0, phi, participates,
                             grad, [phi, m](std::size_t i, Index j) { return phi[j] - m[i]; });
}

template class MinimumPressureGradient<2>;
template class MinimumPressureGradient<3>;

namespace {

template <int Dim>
typename GradientScheme<Dim>::Registry::Entry minimumPressureEntry() {
    return {"minimumPressure",
            {"Pmin"},
            "Koshizuka, Nobe & Oka 1998: (d/n0) sum (phi_j - min phi) r_ij w / r^2",
            [] { return std::make_unique<MinimumPressureGradient<Dim>>(); }};
}

RegisterModel<GradientScheme<2>::Registry> registerMinimumPressure2{minimumPressureEntry<2>()};
RegisterModel<GradientScheme<3>::Registry> registerMinimumPressure3{minimumPressureEntry<3>()};

} // namespace

} // namespace mps
