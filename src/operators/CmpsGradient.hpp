#pragma once

#include "operators/Gradient.hpp"

#include <vector>

namespace mps {

//- eq (7), CMPS (Khayyer & Gotoh 2008): c_ij = (phi_i + phi_j) - (phiMin_i + phiMin_j).
//  c_ij is symmetric in i, j, so pair terms are equal, opposite and along r_ij: as a pressure
//  force it conserves linear and angular momentum, and (c_ij >= 0) every neighbour repels.
//  It is not consistent: on a full lattice a linear field gives zero (the phi_i + phi_j part
//  and the phiMin part both sum to the eq (6) gradient and cancel).
template <int Dim>
class CmpsGradient final : public GradientScheme<Dim> {
public:
    void apply(std::span<const Vector<Dim>> x, const NeighbourList& list, const Kernel& kernel,
               double re, double n0, std::span<const double> phi,
               std::span<const std::uint8_t> participates,
               std::span<Vector<Dim>> grad) const override;
    std::string name() const override { return "CMPS"; }

private:
    // Local minima, kept between calls: the gradient runs every step.
    mutable std::vector<double> phiMin_;
};

} // namespace mps
