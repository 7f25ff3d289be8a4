#pragma once

#include "kernels/Kernel.hpp"

namespace mps {

//- KF4 (Koshizuka & Oka 1996 in Table 1 of the paper), q = r/re:
//    w = 2 - (2q)^2 for q <= 1/2,   w = (2q - 2)^2 for 1/2 < q < 1.
//  Table 1 prints the first piece as -2q^2 + 2, which jumps from 1.5 to 1 at q = 1/2; with the
//  bracket restored, -(2q)^2, both pieces give 1 and slope -4 there (C1).
class KoshizukaOkaKernel final : public Kernel {
public:
    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "KF4"; }
};

//- weight() and derivative() inline: pair loops call them on the concrete class
//  (KernelDispatch.hpp).
inline double KoshizukaOkaKernel::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = r / re;
    // Table 1 of the paper, KF4, with the first piece's bracket corrected
    if (q <= 0.5) {
        return 2.0 - 4.0 * q * q;
    }
    const double a = 1.0 - q;
    return 4.0 * a * a;
}

inline double KoshizukaOkaKernel::derivative(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = r / re;
    return (q <= 0.5 ? -8.0 * q : -8.0 * (1.0 - q)) / re; // d/dr of KF4
}

} // namespace mps
