#pragma once

#include "particles/ParticleSet.hpp"

#include <filesystem>

namespace mps {

//- Write a particle set as a VTK XML unstructured grid (.vtu) that ParaView opens directly.
//
//  One VTK_VERTEX cell per particle (so ParaView draws points); binary appended raw data, no
//  compression, Float64 everywhere so a read gives back the same bits. Point data:
//  velocity (3 components), pressure, numberDensity, kind (UInt8, the ParticleKind values),
//  and every optional scalar (1 component) and vector (3 components) field under its own
//  name. 2D sets are written with z = 0 for points and vectors. Field data: TimeValue (the
//  ParaView convention, one double) and mpsDimension (int, 2 or 3; checked by readVtu).
//
//  The write is atomic (writeFileAtomically): `file` is either the previous complete file or
//  the new complete file. Throws mps::Error naming `file` on any failure, including a missing
//  directory and an optional field whose name clashes with another array.
template <int Dim>
void writeVtu(const std::filesystem::path& file, const ParticleSet<Dim>& set, double time);

extern template void writeVtu<2>(const std::filesystem::path&, const ParticleSet<2>&, double);
extern template void writeVtu<3>(const std::filesystem::path&, const ParticleSet<3>&, double);

} // namespace mps
