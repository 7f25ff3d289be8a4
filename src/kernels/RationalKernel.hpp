#pragma once

#include "kernels/Kernel.hpp"

#include <algorithm>

namespace mps {

//- KF5 ("Oak institute" in Table 1 of the paper): the standard MPS weight of Koshizuka & Oka
//  1996, w = re/r - 1 for r < re. Table 1 prints r/re - 1, which is negative on [0, re).
//
//  w is singular at r = 0; that steep rise is what repels particles that come too close, but
//  coincident particles would give an infinite n. So r is clamped from below at
//  minDistanceRatio * re (default 0.01, where w = 99, about 15 n0 at re = 2.1 l0): the guard
//  only binds far inside the collision distance (0.5 l0 ~ 0.24 re), keeps w finite, continuous
//  and non-increasing.
class RationalKernel final : public Kernel {
public:
    static constexpr double defaultMinDistanceRatio = 0.01;

    explicit RationalKernel(double minDistanceRatio = defaultMinDistanceRatio);

    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "KF5"; }

    double minDistanceRatio() const { return minDistanceRatio_; }

private:
    double minDistanceRatio_;
};

//- weight() and derivative() inline: pair loops call them on the concrete class
//  (KernelDispatch.hpp).
inline double RationalKernel::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double q = std::max(r / re, minDistanceRatio_);
    return 1.0 / q - 1.0; // KO96 re/r - 1 (Table 1 of the paper, KF5, corrected)
}

inline double RationalKernel::derivative(double r, double re) const {
    if (r >= re || r / re < minDistanceRatio_) {
        return 0.0; // w is held at its clamp below minDistanceRatio re
    }
    const double q = r / re;
    return -1.0 / (q * q * re); // d/dr of KF5: -re/r^2
}

} // namespace mps
