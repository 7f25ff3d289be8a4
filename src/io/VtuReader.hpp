#pragma once

#include "particles/ParticleSet.hpp"

#include <filesystem>

namespace mps {

//- Read a particle set written by writeVtu (or any .vtu with the same point arrays).
//
//  Required point data: velocity (3 components), pressure, numberDensity, kind (integral
//  ParticleKind values). Every other point array becomes an optional field: 1 component ->
//  scalar field, 3 components -> vector field truncated to Dim; arrays with other component
//  counts are skipped with a warning. Point coordinates are truncated to Dim.
//
//  The dimension is checked against the field data mpsDimension; a file without it is
//  accepted as 3D, and as 2D only if every point has z = 0. If `time` is given, it receives
//  the field data TimeValue, which is then required.
//
//  Throws mps::Error naming the file for a missing, unreadable, truncated or corrupt file, a
//  wrong dimension, missing or mis-shaped required arrays and kind values that are not a
//  ParticleKind.
template <int Dim>
ParticleSet<Dim> readVtu(const std::filesystem::path& file, double* time = nullptr);

extern template ParticleSet<2> readVtu<2>(const std::filesystem::path&, double*);
extern template ParticleSet<3> readVtu<3>(const std::filesystem::path&, double*);

} // namespace mps
