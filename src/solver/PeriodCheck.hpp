#pragma once

#include "neighbourSearch/Periodicity.hpp"
#include "particles/ParticleSet.hpp"

#include <string>

namespace mps {

//- Every particle of the start state lies inside the period along each periodic axis; throws
//  Error naming the first one that does not. Particles outside it are walls or dummies at the
//  periodic ends: particles generated before tank.periodic was set (or by hand), which would sit
//  on top of the fluid's images across the seam.
template <int Dim>
void checkInsidePeriod(const ParticleSet<Dim>& set, const Periodicity& periodicity,
                       const std::string& where);

} // namespace mps
