#include "kernels/QuarticSplineKernel.hpp"

namespace mps {

QuarticSplineKernel::QuarticSplineKernel(Support support)
    : support_(support), sPerQ_(support == Support::rescaled ? 2.5 : 1.0) {}

namespace {

const std::string supportNames[] = {"rescaled", "literal"};

RegisterModel<Kernel::Registry> registerQuarticSpline{
    {"KF2",
     {"quarticSpline"},
     "quartic M5 B-spline, support rescaled to re; coefficient support (rescaled | literal)",
     [](const Dictionary& coeffs) -> std::unique_ptr<Kernel> {
         const std::string support = coeffs.getChoiceOrDefault("support", supportNames, "rescaled");
         return std::make_unique<QuarticSplineKernel>(support == "rescaled"
                                                          ? QuarticSplineKernel::Support::rescaled
                                                          : QuarticSplineKernel::Support::literal);
     }}};

} // namespace

} // namespace mps
