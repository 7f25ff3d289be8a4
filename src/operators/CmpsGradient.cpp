#include "operators/CmpsGradient.hpp"

#include "operators/GradientSum.hpp"
#include "operators/LocalMinimum.hpp"

#include <vector>

namespace mps {

template <int Dim>
void CmpsGradient<Dim>::apply(std::span<const Vector<Dim>> x, const NeighbourList& list,
                              const Kernel& kernel, double re, double n0,
                              std::span<const double> phi,
                              std::span<const std::uint8_t> participates,
                              std::span<Vector<Dim>> grad) const {
    phiMin_.resize(phi.size());
    localMinimum(list, re, phi, participates, phiMin_);
    const std::span<const double> m(phiMin_);
    detail::gradientSum<Dim>("CMPS gradient", x, list, kernel, re, n0, phi, participates, grad,
                             [phi, m](std::size_t i, Index j) {
                                 return (phi[i] + phi[j]) - (m[i] + m[j]); // eq (7)
                             });
}

template class CmpsGradient<2>;
template class CmpsGradient<3>;

namespace {

template <int Dim>
typename GradientScheme<Dim>::Registry::Entry cmpsEntry() {
    return {"CMPS",
            {},
            "eq (7), Khayyer & Gotoh 2008: (d/n0) sum ((phi_i + phi_j) - (min_i + min_j)) r_ij w / "
            "r^2, momentum conserving",
            [] { return std::make_unique<CmpsGradient<Dim>>(); }};
}

RegisterModel<GradientScheme<2>::Registry> registerCmps2{cmpsEntry<2>()};
RegisterModel<GradientScheme<3>::Registry> registerCmps3{cmpsEntry<3>()};

} // namespace

} // namespace mps
