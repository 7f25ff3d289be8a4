#pragma once

#include <cstddef>

namespace mps {

//- Slack reserved when a per-step array must grow: 1/16 of the new size.
inline constexpr std::size_t growthSlackDivisor = 16;

//- v.resize(n), reserving n/16 more when it has to reallocate. Arrays sized by the pairs or the
//  matrix entries of a step creep up by a few entries from one step to the next; from an exact
//  capacity, std::vector would reallocate to twice the size on the first step that grows: twice
//  the memory, and tens of MB of fresh pages faulted in within that step (~100 ms at 10^6
//  particles on this machine's virtual CPUs).
template <class Vector>
void resizeWithSlack(Vector& v, std::size_t n) {
    if (n > v.capacity()) {
        v.reserve(n + n / growthSlackDivisor);
    }
    v.resize(n);
}

} // namespace mps
