#include "operators/Discretisation.hpp"

#include <algorithm>

namespace mps {

double EffectiveRadii::largest() const {
    return std::max({numberDensity, gradient, laplacian});
}

const char* EffectiveRadii::largestKey() const {
    const double r = largest();
    return r == numberDensity ? "effectiveRadius.numberDensity"
           : r == gradient    ? "effectiveRadius.gradient"
                              : "effectiveRadius.laplacian";
}

template <int Dim>
Discretisation<Dim>::Discretisation(const Kernel& kernel, double spacing,
                                    const EffectiveRadii& radiiInSpacings, Lattice lattice,
                                    const Kernel* laplacianWeight)
    : kernel_(&kernel), kernelType_(kernelTypeOf(kernel)),
      laplacianWeight_(laplacianWeight != nullptr ? laplacianWeight : &kernel),
      laplacianWeightType_(kernelTypeOf(*laplacianWeight_)), spacing_(spacing),
      radii_(radiiInSpacings), lattice_(lattice), numberDensity_(at(kernel, radii_.numberDensity)),
      gradient_(at(kernel, radii_.gradient)), laplacian_(at(*laplacianWeight_, radii_.laplacian)) {}

template <int Dim>
OperatorRadius Discretisation<Dim>::at(const Kernel& weight, double radiusInSpacings) const {
    const double re = radiusInSpacings * spacing_;
    const auto reference = referenceDensity<Dim>(weight, re, spacing_, lattice_); // eqs (4)-(5)
    return {re, reference.n0, reference.lambda};
}

template class Discretisation<2>;
template class Discretisation<3>;

} // namespace mps
