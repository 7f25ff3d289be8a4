#pragma once

#include <array>

namespace mps {

//- Array names shared by writeVtu and readVtu; they are the file format, so they never change.
inline constexpr const char* vtuVelocityName = "velocity";
inline constexpr const char* vtuPressureName = "pressure";
inline constexpr const char* vtuNumberDensityName = "numberDensity";
inline constexpr const char* vtuKindName = "kind";
inline constexpr std::array<const char*, 4> vtuRequiredArrays{vtuVelocityName, vtuPressureName,
                                                              vtuNumberDensityName, vtuKindName};

//- Field data: the time (ParaView's convention) and the dimension of the set.
inline constexpr const char* vtuTimeValueName = "TimeValue";
inline constexpr const char* vtuDimensionName = "mpsDimension";

} // namespace mps
