#pragma once

#include "core/Dictionary.hpp"

#include <string>
#include <vector>

namespace mps {

//- The most stations a function object lays along a window: a million spacings is kilometres at
//  any spacing a case uses, so a longer window is a typo (1e30), not a measurement.
inline constexpr double maxStations = 1e6;

//- Stations start, start + step, ... up to end (within round-off), counted rather than summed
//  (x += step stalls once x is large). A window of more than maxStations steps is an error located
//  at `key` of dict that also names `otherKey` (the window's other end).
std::vector<double> evenStations(double start, double end, double step, const Dictionary& dict,
                                 const std::string& key, const std::string& otherKey);

} // namespace mps
