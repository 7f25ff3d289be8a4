#pragma once

#include "kernels/Kernel.hpp"

namespace mps {

//- KF2 ("Violeau et al. 2007" in Table 1 of the paper): Schoenberg's quartic M5 B-spline
//    W4(s) = (5/2 - s)^4 - 5 (3/2 - s)^4 + 10 (1/2 - s)^4, dropping each bracket once negative,
//  which is C2 with support s < 5/2. (Table 1 calls it neither; it is a quartic, not a quintic.)
//
//  Table 1 prints it with s = r/re, breakpoints up to 5/2 re, and "0 for re < r": the two
//  statements contradict each other.
//  - `rescaled` (default): s = 5/2 r/re, so the spline's own support is exactly re.
//  - `literal`: s = r/re cut at re as the last printed line says; w jumps from 4.75 to 0 at re
//    (w(0) = 14.375).
//  The other literal reading (s = r/re, support 5/2 re) is `rescaled` with re multiplied by
//  5/2, so it needs no option of its own. The constant 96/(1199 pi) is dropped.
class QuarticSplineKernel final : public Kernel {
public:
    enum class Support { rescaled, literal };

    explicit QuarticSplineKernel(Support support = Support::rescaled);

    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "KF2"; }

    Support support() const { return support_; }

private:
    Support support_;
    double sPerQ_; // s = sPerQ_ r/re
};

//- weight() and derivative() inline: pair loops call them on the concrete class
//  (KernelDispatch.hpp).
inline double QuarticSplineKernel::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double s = sPerQ_ * r / re;
    const auto pow4 = [](double a) { return (a * a) * (a * a); };
    // Table 1 of the paper, KF2 (M5 spline), pieces in s
    double w = pow4(2.5 - s);
    if (s < 1.5) {
        w -= 5.0 * pow4(1.5 - s);
    }
    if (s < 0.5) {
        w += 10.0 * pow4(0.5 - s);
    }
    return w;
}

inline double QuarticSplineKernel::derivative(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double s = sPerQ_ * r / re;
    const auto pow3 = [](double a) { return a * a * a; };
    // d/ds of KF2's pieces, times ds/dr
    double slope = -4.0 * pow3(2.5 - s);
    if (s < 1.5) {
        slope += 20.0 * pow3(1.5 - s);
    }
    if (s < 0.5) {
        slope -= 40.0 * pow3(0.5 - s);
    }
    return slope * sPerQ_ / re;
}

} // namespace mps
