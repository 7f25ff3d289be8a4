#pragma once

#include "operators/Gradient.hpp"

#include <vector>

namespace mps {

//- Koshizuka, Nobe & Oka 1998: eq (6) with phi_i replaced by its local minimum,
//  c_ij = phi_j - phiMin_i >= 0. Every pair term then points from i to j, so as a pressure
//  force (-grad P) every neighbour repels: stable against clustering, but momentum is not
//  conserved. On a full lattice the phiMin_i term sums to zero, so it equals eq (6) there.
template <int Dim>
class MinimumPressureGradient final : public GradientScheme<Dim> {
public:
    void apply(std::span<const Vector<Dim>> x, const NeighbourList& list, const Kernel& kernel,
               double re, double n0, std::span<const double> phi,
               std::span<const std::uint8_t> participates,
               std::span<Vector<Dim>> grad) const override;
    std::string name() const override { return "minimumPressure"; }

private:
    // Local minima, kept between calls: the gradient runs every step.
    mutable std::vector<double> phiMin_;
};

} // namespace mps
