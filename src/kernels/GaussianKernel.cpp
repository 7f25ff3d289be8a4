#include "kernels/GaussianKernel.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps {

GaussianKernel::GaussianKernel(double alpha, Form form) : alpha_(alpha), form_(form) {
    if (!(alpha > 0.0 && alpha <= 1.0)) {
        throw Error(fmt::format("KF1: alpha = {} must be in (0, 1]", alpha));
    }
    tail_ = std::exp(-1.0 / (alpha * alpha));
    scale_ = form == Form::shifted ? 1.0 / (1.0 - tail_) : 1.0;
}

namespace {

const std::string formNames[] = {"shifted", "literal"};

RegisterModel<Kernel::Registry> registerGaussian{
    {"KF1",
     {"gaussian"},
     "Gaussian cut at re, shifted to vanish there; coefficients alpha (1/3), form (shifted | "
     "literal)",
     [](const Dictionary& coeffs) -> std::unique_ptr<Kernel> {
         const double alpha = coeffs.getOrDefault("alpha", 1.0 / 3.0, Range{0.0, 1.0, true, false});
         const std::string form = coeffs.getChoiceOrDefault("form", formNames, "shifted");
         return std::make_unique<GaussianKernel>(alpha, form == "shifted"
                                                            ? GaussianKernel::Form::shifted
                                                            : GaussianKernel::Form::literal);
     }}};

} // namespace

} // namespace mps
