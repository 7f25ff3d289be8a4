#pragma once

#include "kernels/Kernel.hpp"

namespace mps {

//- KF3 (Belytschko et al. 1996 in Table 1 of the paper): w = 1 - 6q^2 + 8q^3 - 3q^4, q = r/re.
//  Used as printed: w, w' and w'' all vanish at q = 1.
class BelytschkoQuarticKernel final : public Kernel {
public:
    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "KF3"; }
};

//- weight() and derivative() inline: pair loops call them on the concrete class
//  (KernelDispatch.hpp).
inline double BelytschkoQuarticKernel::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = r / re;
    return 1.0 + q * q * (-6.0 + q * (8.0 - 3.0 * q)); // Table 1 of the paper, KF3
}

inline double BelytschkoQuarticKernel::derivative(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = r / re;
    return q * (-12.0 + q * (24.0 - 12.0 * q)) / re; // d/dr of KF3
}

} // namespace mps
