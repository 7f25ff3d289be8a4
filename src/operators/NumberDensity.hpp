#pragma once

#include "kernels/Kernel.hpp"
#include "neighbourSearch/NeighbourList.hpp"

#include <span>

namespace mps {

//- eq (3): n_i = sum_{j != i} w(r_ij) over every neighbour (fluid, wall and dummy alike). The
//  list's radius must be >= re; pairs with r >= re contribute 0.
void numberDensity(const NeighbourList& list, const Kernel& kernel, double re, std::span<double> n);

} // namespace mps
