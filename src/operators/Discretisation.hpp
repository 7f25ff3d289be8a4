#pragma once

#include "kernels/KernelDispatch.hpp"
#include "operators/ReferenceDensity.hpp"
#include "particles/Lattice.hpp"

namespace mps {

//- Effective radii of the three operators, as multiples of the particle spacing
//  (`effectiveRadius` of system/mpsSchemes.yaml).
struct EffectiveRadii {
    double numberDensity = 2.1;
    double gradient = 2.1;
    double laplacian = 3.1;

    double largest() const;
    //- The mpsSchemes.yaml key of the largest ("effectiveRadius.laplacian"; the first on a tie).
    const char* largestKey() const;
};

//- One operator's radius re [m] and its reference values on the case's lattice (eqs 4-5).
struct OperatorRadius {
    double re = 0.0;
    double n0 = 0.0;
    double lambda = 0.0; // m^2
};

//- How a case discretises its operators: the kernel (Table 1 of the paper), the particle
//  spacing and lattice, and each operator's effective radius with its n0 and lambda, computed
//  once here (the one place they are). Built by MpsSchemes from system/mpsSchemes.yaml; the
//  operators take it, with the pair weights of a step, through Neighbourhood. Keeps a reference
//  to the kernel, which must outlive it.
template <int Dim>
class Discretisation {
public:
    //- laplacianWeight: the pair weight of eq (8)'s sum when it is not the kernel (the
    //  higher-order Laplacian's, HigherOrderLaplacianWeight), or nullptr; kept by reference.
    Discretisation(const Kernel& kernel, double spacing, const EffectiveRadii& radiiInSpacings,
                   Lattice lattice = Lattice::square, const Kernel* laplacianWeight = nullptr);

    const Kernel& kernel() const { return *kernel_; }
    //- f(the kernel as its own class): a pair loop inside f calls its weight() and derivative()
    //  inline, with no virtual call a pair (KernelDispatch.hpp).
    template <class F>
    decltype(auto) withKernel(F&& f) const {
        return withKernelType(*kernel_, kernelType_, f);
    }
    //- The same with eq (8)'s pair weight: the kernel, or the higher-order Laplacian's.
    const Kernel& laplacianWeight() const { return *laplacianWeight_; }
    template <class F>
    decltype(auto) withLaplacianWeight(F&& f) const {
        return withKernelType(*laplacianWeight_, laplacianWeightType_, f);
    }
    double spacing() const { return spacing_; }
    Lattice lattice() const { return lattice_; }
    const EffectiveRadii& radiiInSpacings() const { return radii_; }

    //- eq (3) and the free surface and source (re_n); eqs (6)-(7) (re_grad); eq (8) (re_lap).
    const OperatorRadius& numberDensity() const { return numberDensity_; }
    const OperatorRadius& gradient() const { return gradient_; }
    const OperatorRadius& laplacian() const { return laplacian_; }
    double largestRadius() const { return radii_.largest() * spacing_; }

    //- n0 and lambda at another radius (function objects' smoothing, analyses).
    ReferenceDensity<Dim> reference(double re) const {
        return referenceDensity<Dim>(*kernel_, re, spacing_, lattice_);
    }

private:
    OperatorRadius at(const Kernel& weight, double radiusInSpacings) const;

    const Kernel* kernel_;
    KernelType kernelType_;
    const Kernel* laplacianWeight_;
    KernelType laplacianWeightType_;
    double spacing_;
    EffectiveRadii radii_;
    Lattice lattice_;
    OperatorRadius numberDensity_;
    OperatorRadius gradient_;
    OperatorRadius laplacian_;
};

} // namespace mps
