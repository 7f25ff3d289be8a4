#include "kernels/CubicSplineKernel.hpp"

namespace mps {

namespace {

RegisterModel<Kernel::Registry> registerCubicSpline{
    {"KF6",
     {"cubicSpline"},
     "cubic B-spline with h = re/2 (Shao & Lo 2003), C2; no coefficients",
     [](const Dictionary&) -> std::unique_ptr<Kernel> {
         return std::make_unique<CubicSplineKernel>();
     }}};

} // namespace

} // namespace mps
