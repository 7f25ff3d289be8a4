#pragma once

#include "core/Types.hpp"

#include <cstdint>
#include <span>

namespace mps {

//- What each unknown of a pressure system is: the index of its particle, and the particle set's
//  layout version, which changes whenever particle indices are renumbered (the sort by cell,
//  removals). Two systems with the same layout version and particle count number the same
//  particles alike, so a preconditioner may carry its setup from one time step to the next.
struct UnknownIdentity {
    std::span<const Index> particleOf; // per unknown
    std::uint64_t layout = 0;
    std::size_t particles = 0;
};

} // namespace mps
