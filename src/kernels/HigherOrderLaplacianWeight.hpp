#pragma once

#include "kernels/Kernel.hpp"

#include <algorithm>

namespace mps {

//- The pair weight of the higher-order Laplacian HL (Khayyer & Gotoh, Appl. Ocean Res. 32, 2010):
//  the divergence of a kernel-derivative gradient, <lap phi>_i = (1/n0) sum_j phi_ij (w'' - w'/r)
//  in 2D, which for KF5 (w = re/r - 1) is K(r) = 3 re / r^3 (docs/numerics-operators.md,
//  "Higher-order Laplacian"). Only this form is verified (against the public code of
//  rubensamarojr/mps_operators; the general and 3-D forms are not), so MpsSchemes offers HL
//  with KF5 in 2D only. Used in place of w in eq (8)'s sum, with its own lattice n0 and lambda
//  (Discretisation): the factor 2d / (lambda n0) = 2d / sum_j r_j^2 K(r_j) makes HL exact for
//  |x|^2 on the lattice, as lambda does for eq (8). r is clamped from below as KF5's w is, at
//  minDistanceRatio re, so coincident particles get a finite weight. Not a selectable kernel.
class HigherOrderLaplacianWeight final : public Kernel {
public:
    explicit HigherOrderLaplacianWeight(double minDistanceRatio)
        : minDistanceRatio_(minDistanceRatio) {}

    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "HL(KF5)"; }

private:
    double minDistanceRatio_;
};

inline double HigherOrderLaplacianWeight::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = std::max(r / re, minDistanceRatio_);
    return 3.0 / (q * q * q * re * re); // Khayyer & Gotoh 2010, KF5 in 2D: 3 re / r^3
}

inline double HigherOrderLaplacianWeight::derivative(double r, double re) const {
    if (r >= re || r / re < minDistanceRatio_) {
        return 0.0; // held at its clamp below minDistanceRatio re
    }
    const double q = r / re;
    return -9.0 / (q * q * q * q * re * re * re); // d/dr of 3 re / r^3
}

} // namespace mps
