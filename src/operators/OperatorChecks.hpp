#pragma once

#include "core/Error.hpp"
#include "neighbourSearch/NeighbourList.hpp"

#include <cstddef>
#include <fmt/core.h>

namespace mps::detail {

//- Argument checks shared by the operators: a field of the wrong length or a neighbour list
//  built for a smaller radius would silently give wrong sums.
inline void requireFieldSize(const char* op, const char* field, std::size_t size,
                             const NeighbourList& list) {
    if (size != list.size()) {
        throw Error(fmt::format("{}: field '{}' has {} values for {} particles", op, field, size,
                                list.size()));
    }
}

inline void requireRadius(const char* op, const NeighbourList& list, double re) {
    if (!(re > 0.0) || list.radius < re) {
        throw Error(fmt::format(
            "{}: effective radius {} must be positive and within the neighbour list radius {}", op,
            re, list.radius));
    }
}

} // namespace mps::detail
