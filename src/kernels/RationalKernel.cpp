#include "kernels/RationalKernel.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace mps {

RationalKernel::RationalKernel(double minDistanceRatio) : minDistanceRatio_(minDistanceRatio) {
    if (!(minDistanceRatio > 0.0 && minDistanceRatio <= 0.5)) {
        throw Error(
            fmt::format("KF5: minDistanceRatio = {} must be in (0, 0.5]", minDistanceRatio));
    }
}

namespace {

RegisterModel<Kernel::Registry> registerRational{
    {"KF5",
     {"rational"},
     "re/r - 1 (Koshizuka & Oka 1996), r clamped at minDistanceRatio re; coefficient "
     "minDistanceRatio (0.01)",
     [](const Dictionary& coeffs) -> std::unique_ptr<Kernel> {
         return std::make_unique<RationalKernel>(
             coeffs.getOrDefault("minDistanceRatio", RationalKernel::defaultMinDistanceRatio,
                                 Range{0.0, 0.5, true, false}));
     }}};

} // namespace

} // namespace mps
