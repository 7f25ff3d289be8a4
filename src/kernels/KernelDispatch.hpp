#pragma once

#include "kernels/BelytschkoQuarticKernel.hpp"
#include "kernels/CubicSplineKernel.hpp"
#include "kernels/GaussianKernel.hpp"
#include "kernels/HigherOrderLaplacianWeight.hpp"
#include "kernels/Kernel.hpp"
#include "kernels/KoshizukaOkaKernel.hpp"
#include "kernels/QuarticSplineKernel.hpp"
#include "kernels/RationalKernel.hpp"

#include <cstdint>

namespace mps {

//- The concrete class of a Kernel, found once (kernelTypeOf) so that a pair loop can be run on
//  it (withKernelType): the loop then calls K::weight inline, with no virtual call a pair
//  (docs/performance.md, "Pair weights: stored or computed"). A kernel class not listed here (one
//  registered elsewhere) runs as `other`, through the virtual weight(): the same values, slower.
//  A new kernel of Table 1's kind is added to the enum, kernelTypeOf and the switch.
enum class KernelType : std::uint8_t {
    other,
    gaussian,
    quarticSpline,
    belytschkoQuartic,
    koshizukaOka,
    rational,
    cubicSpline,
    higherOrderLaplacian
};

inline KernelType kernelTypeOf(const Kernel& kernel) {
    if (dynamic_cast<const GaussianKernel*>(&kernel) != nullptr) {
        return KernelType::gaussian;
    }
    if (dynamic_cast<const QuarticSplineKernel*>(&kernel) != nullptr) {
        return KernelType::quarticSpline;
    }
    if (dynamic_cast<const BelytschkoQuarticKernel*>(&kernel) != nullptr) {
        return KernelType::belytschkoQuartic;
    }
    if (dynamic_cast<const KoshizukaOkaKernel*>(&kernel) != nullptr) {
        return KernelType::koshizukaOka;
    }
    if (dynamic_cast<const RationalKernel*>(&kernel) != nullptr) {
        return KernelType::rational;
    }
    if (dynamic_cast<const CubicSplineKernel*>(&kernel) != nullptr) {
        return KernelType::cubicSpline;
    }
    if (dynamic_cast<const HigherOrderLaplacianWeight*>(&kernel) != nullptr) {
        return KernelType::higherOrderLaplacian;
    }
    return KernelType::other;
}

//- f(kernel as its concrete class), type = kernelTypeOf(kernel).
template <class F>
decltype(auto) withKernelType(const Kernel& kernel, KernelType type, F&& f) {
    switch (type) {
    case KernelType::gaussian:
        return f(static_cast<const GaussianKernel&>(kernel));
    case KernelType::quarticSpline:
        return f(static_cast<const QuarticSplineKernel&>(kernel));
    case KernelType::belytschkoQuartic:
        return f(static_cast<const BelytschkoQuarticKernel&>(kernel));
    case KernelType::koshizukaOka:
        return f(static_cast<const KoshizukaOkaKernel&>(kernel));
    case KernelType::rational:
        return f(static_cast<const RationalKernel&>(kernel));
    case KernelType::cubicSpline:
        return f(static_cast<const CubicSplineKernel&>(kernel));
    case KernelType::higherOrderLaplacian:
        return f(static_cast<const HigherOrderLaplacianWeight&>(kernel));
    case KernelType::other:
        break;
    }
    return f(kernel);
}

} // namespace mps
