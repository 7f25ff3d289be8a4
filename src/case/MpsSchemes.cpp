#include "case/MpsSchemes.hpp"

#include "core/Dictionary.hpp"
#include "operators/Gradient.hpp"

#include <algorithm>

namespace mps {

double EffectiveRadii::largest() const {
    return std::max({numberDensity, gradient, laplacian});
}

MpsSchemes MpsSchemes::read(const Dictionary& dict) {
    MpsSchemes s;
    s.particleSpacing = dict.get("particleSpacing", Range::positive());
    s.kernel = Kernel::New(dict);

    // A radius of one spacing or less sees no lattice neighbour (w = 0 at r >= re); beyond ten
    // spacings a 2D particle has over 300 neighbours, which is a typo, not a choice.
    const Range radius{1.0, 10.0, true, false};
    const Dictionary radii = dict.subDictOrEmpty("effectiveRadius");
    s.radiiInSpacings.numberDensity = radii.getOrDefault("numberDensity", 2.1, radius);
    s.radiiInSpacings.gradient = radii.getOrDefault("gradient", 2.1, radius);
    s.radiiInSpacings.laplacian = radii.getOrDefault("laplacian", 3.1, radius);

    // Pressure gradient (eqs 6-7). The scheme names are the same in 2D and 3D; the solver
    // builds the scheme of its dimension from the name.
    s.gradientScheme = dict.selectOrDefault<GradientScheme<2>::Registry>("gradient", "CMPS").name;

    dict.checkUnknownKeys();
    return s;
}

MpsSchemes MpsSchemes::read(const std::filesystem::path& caseDir) {
    return read(Dictionary::fromFile(caseDir / "system/mpsSchemes.yaml", "system/mpsSchemes.yaml"));
}

} // namespace mps
