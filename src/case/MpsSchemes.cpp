#include "case/MpsSchemes.hpp"

#include "core/Dictionary.hpp"
#include "kernels/HigherOrderLaplacianWeight.hpp"
#include "kernels/RationalKernel.hpp"
#include "operators/CorrectedGradient.hpp"
#include "operators/Gradient.hpp"

#include <algorithm>
#include <array>
#include <fmt/core.h>

namespace mps {

template <int Dim>
MpsSchemes<Dim> MpsSchemes<Dim>::read(const Dictionary& dict) {
    MpsSchemes s;
    s.particleSpacing = dict.get("particleSpacing", Range::positive());
    s.particleSpacingAt = dict.location("particleSpacing");
    s.kernel = Kernel::New(dict);
    // The lattice the generator puts particles on and the reference values are summed over
    // (docs/numerics-particles.md "Hexagonal lattice").
    static const std::array<std::string, 2> lattices{"square", "hexagonal"};
    s.lattice = dict.getChoiceOrDefault("lattice", lattices, "square") == "hexagonal"
                    ? Lattice::hexagonal
                    : Lattice::square;
    if (Dim == 3 && s.lattice == Lattice::hexagonal) {
        dict.fail("lattice", "the hexagonal lattice is two-dimensional only; a 3-D case takes "
                             "'square'");
    }

    // A radius of one spacing or less sees no lattice neighbour (w = 0 at r >= re); beyond ten
    // spacings a 2D particle has over 300 neighbours, which is a typo, not a choice.
    const Range radius{1.0, 10.0, true, false};
    const Dictionary radii = dict.subDictOrEmpty("effectiveRadius");
    s.radiiInSpacings.numberDensity = radii.getOrDefault("numberDensity", 2.1, radius);
    s.radiiInSpacings.gradient = radii.getOrDefault("gradient", 2.1, radius);
    s.radiiInSpacings.laplacian = radii.getOrDefault("laplacian", 3.1, radius);
    // The Laplacian of eq (8) (pressure matrix and viscous term): standard (KO96) or HL
    // (Khayyer & Gotoh 2010), whose verified form is KF5's in 2D (HigherOrderLaplacianWeight.hpp).
    static const std::array<std::string, 2> laplacians{"standard", "higherOrder"};
    if (dict.getChoiceOrDefault("laplacian", laplacians, "standard") == "higherOrder") {
        const auto* rational = dynamic_cast<const RationalKernel*>(s.kernel.get());
        if (Dim != 2 || rational == nullptr) {
            dict.fail("laplacian",
                      fmt::format("laplacian: higherOrder (Khayyer & Gotoh 2010) is verified for "
                                  "KF5 in 2D only; this case has {} in {}D: use laplacian: "
                                  "standard or kernel: KF5",
                                  s.kernel->name(), Dim));
        }
        s.laplacianWeight =
            std::make_unique<HigherOrderLaplacianWeight>(rational->minDistanceRatio());
    }
    s.discretisation = std::make_unique<const Discretisation<Dim>>(
        *s.kernel, s.particleSpacing, s.radiiInSpacings, s.lattice, s.laplacianWeight.get());

    // Pressure gradient (eqs 6-7). Default minimumPressure: CMPS (eq 7) gives zero for a linear
    // field in the bulk (docs/numerics-operators.md, "Gradient"), so it cannot hold still water up.
    s.gradient = CorrectedGradient<Dim>::wrap(
        dict,
        dict.selectOrDefault<typename GradientScheme<Dim>::Registry>("gradient", "minimumPressure")
            .factory());
    s.freeSurface = FreeSurfaceCriterion<Dim>::New(dict);
    s.collision = CollisionSettings::read(dict);
    s.shifting = ParticleShifting<Dim>::New(dict, *s.discretisation);

    dict.checkUnknownKeys();
    return s;
}

template <int Dim>
MpsSchemes<Dim> MpsSchemes<Dim>::read(const std::filesystem::path& caseDir) {
    return read(Dictionary::fromFile(caseDir / "system/mpsSchemes.yaml", "system/mpsSchemes.yaml"));
}

template struct MpsSchemes<2>;
template struct MpsSchemes<3>;

} // namespace mps
