#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"

#include <cstddef>
#include <memory>
#include <string>

namespace mps {

//- A weight function w(r) of Table 1 of the paper (kernels KF1..KF6).
//
//  MPS uses w only through ratios (w/n0 in the gradient, w/(lambda n0) in the Laplacian,
//  n/n0 in the pressure source), so normalisation constants such as Table 1's 96/(1199 pi) or
//  40/(7 pi re^2) cancel and are dropped: every kernel is scaled to a convenient value at r = 0.
//  The support is exactly [0, re): w(r) = 0 for r >= re, so a neighbour list built for re
//  holds every pair that contributes.
class Kernel {
public:
    static constexpr const char* familyName = "kernel";
    //- The factory takes the kernel's coefficient dictionary.
    using Registry = mps::Registry<Kernel, const Dictionary&>;

    virtual ~Kernel() = default;

    //- w(r) for effective radius re; exactly 0 for r >= re.
    virtual double weight(double r, double re) const = 0;

    //- dw/dr at r for effective radius re; 0 for r >= re (and where w is held constant). For
    //  what needs the kernel's slope (the Fickian shifting's concentration gradient).
    virtual double derivative(double r, double re) const = 0;

    //- Table 1 id: "KF1" .. "KF6".
    virtual std::string name() const = 0;

    //- Build from system/mpsSchemes.yaml: key `kernel` is either a name ("kernel: KF5") or a map
    //  ("kernel: {type: KF1, alpha: 0.3333}") whose other keys are that kernel's coefficients.
    static std::unique_ptr<Kernel> New(const Dictionary& schemes);
    //- As New, with `defaultName` when the key is absent (function objects' smoothing kernels).
    static std::unique_ptr<Kernel> NewOrDefault(const Dictionary& dict,
                                                const std::string& defaultName);
};

} // namespace mps
