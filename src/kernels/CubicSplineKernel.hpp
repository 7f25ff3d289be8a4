#pragma once

#include "kernels/Kernel.hpp"

namespace mps {

//- KF6 (Shao & Lo 2003 in Table 1 of the paper): Monaghan's cubic B-spline with h = re/2, q = r/re:
//    w = 1 - 6q^2 + 6q^3 for q <= 1/2,   w = 2(1 - q)^3 for 1/2 < q < 1.
//  Table 1 prints the second piece as (2 - 2q)^3 = 8(1 - q)^3, four times too large (1 against
//  0.25 at q = 1/2); 2(1 - q)^3 = (2 - 2q)^3 / 4 is the spline, C2 at q = 1/2. The constant
//  40/(7 pi re^2) is dropped.
class CubicSplineKernel final : public Kernel {
public:
    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "KF6"; }
};

//- weight() and derivative() inline: pair loops call them on the concrete class
//  (KernelDispatch.hpp).
inline double CubicSplineKernel::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = r / re;
    // Table 1 of the paper, KF6, second piece divided by 4
    if (q <= 0.5) {
        return 1.0 + q * q * (-6.0 + 6.0 * q);
    }
    const double a = 1.0 - q;
    return 2.0 * a * a * a;
}

inline double CubicSplineKernel::derivative(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = r / re;
    if (q <= 0.5) {
        return q * (-12.0 + 18.0 * q) / re; // d/dr of KF6's first piece
    }
    const double a = 1.0 - q;
    return -6.0 * a * a / re;
}

} // namespace mps
