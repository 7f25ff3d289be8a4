#pragma once

#include "kernels/Kernel.hpp"

#include <cmath>

namespace mps {

//- KF1 (Belytschko et al. 1996 in Table 1 of the paper): a Gaussian of width alpha re cut at re.
//
//  The printed form exp(-(q/alpha)^2) does not vanish at q = 1, so w jumps by e^{-1/alpha^2}
//  at re. The default `shifted` form subtracts that tail and rescales so w(0) = 1 and
//  w(re) = 0: (e^{-(q/alpha)^2} - e^{-1/alpha^2}) / (1 - e^{-1/alpha^2}). `literal` keeps the
//  printed form (with its jump). alpha = 1/3 makes it the SPH Gaussian e^{-(r/h)^2} cut at 3h.
class GaussianKernel final : public Kernel {
public:
    enum class Form { shifted, literal };

    explicit GaussianKernel(double alpha = 1.0 / 3.0, Form form = Form::shifted);

    double weight(double r, double re) const override;
    double derivative(double r, double re) const override;
    std::string name() const override { return "KF1"; }

    double alpha() const { return alpha_; }
    Form form() const { return form_; }

private:
    double alpha_;
    Form form_;
    double tail_;  // e^{-1/alpha^2} = printed w(re-)
    double scale_; // 1/(1 - tail) for the shifted form, 1 for the literal one
};

//- weight() and derivative() inline: pair loops call them on the concrete class
//  (KernelDispatch.hpp).
inline double GaussianKernel::weight(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double s = r / (alpha_ * re);
    const double g = std::exp(-s * s); // Table 1 of the paper, KF1
    // Shifted EFG form (Belytschko et al. 1996): continuous at re.
    return form_ == Form::shifted ? (g - tail_) * scale_ : g;
}

inline double GaussianKernel::derivative(double r, double re) const {
    if (r >= re) {
        return 0.0;
    }
    const double scale = alpha_ * re;
    const double s = r / scale;
    const double slope = -2.0 * s * std::exp(-s * s) / scale; // d/dr of KF1
    return form_ == Form::shifted ? slope * scale_ : slope;
}

} // namespace mps
