#pragma once

#include "core/Application.hpp"

namespace mps {

//- mpsGenerateParticles as a library call: read and check the case's dictionaries, build the
//  particles, check the wall layers, and (unless a dry run) write 0/particles.vtu and
//  particles.pvd. Throws Error on bad input before anything is written.
void generateCase(const CaseOptions& options);

} // namespace mps
