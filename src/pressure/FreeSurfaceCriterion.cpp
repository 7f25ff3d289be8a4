#include "pressure/FreeSurfaceCriterion.hpp"

namespace mps {

template <int Dim>
std::unique_ptr<FreeSurfaceCriterion<Dim>>
FreeSurfaceCriterion<Dim>::New(const Dictionary& schemes) {
    // Coefficients are read through the file's own record in both forms (as for kernels), so
    // defaults are echoed and a misspelt coefficient fails the unknown-key check.
    const Dictionary coeffs = schemes.modelCoeffs("freeSurface");
    const auto& entry = schemes.isDict("freeSurface")
                            ? coeffs.selectOrDefault<Registry>("criterion", "numberDensity")
                            : schemes.selectOrDefault<Registry>("freeSurface", "numberDensity");
    return entry.factory(coeffs);
}

template class FreeSurfaceCriterion<2>;
template class FreeSurfaceCriterion<3>;

} // namespace mps
