#pragma once

#include "case/MpsSchemes.hpp"
#include "generation/ParticleGenerator.hpp"
#include "particles/ParticleSet.hpp"

namespace mps {

//- Fills set.numberDensity() with eq (3) at radius re_n, so the written initial state shows n
//  (neighbours across the tank's periodic axes included).
template <int Dim>
void fillNumberDensity(ParticleSet<Dim>& set, const MpsSchemes<Dim>& schemes,
                       const Periodicity& periodicity);

//- Are the wall and dummy layers deep enough? With the tank full of fluid, every wall particle
//  should see a complete neighbourhood (n/n0 = 1), or the solver would flag it as free surface.
struct WallCompleteness {
    double n0 = 0.0;
    double minRatio = 0.0;     // min n/n0 over wall particles, full tank
    std::size_t belowBeta = 0; // wall particles with n/n0 < beta
};

//- Wall particles within re_n of the open top (nothing above them, by design) are left out.
template <int Dim>
WallCompleteness checkWallCompleteness(const ParticleGenerator<Dim>& generator,
                                       const MpsSchemes<Dim>& schemes, double beta);

} // namespace mps
