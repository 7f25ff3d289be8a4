#pragma once

#include <Eigen/Core>
#include <cstdint>

namespace mps {

//- A fixed-size spatial vector; the dimension is a template parameter everywhere so 3D costs
//  nothing to add.
template <int Dim>
using Vector = Eigen::Matrix<double, Dim, 1>;

//- Particle indices. 32 bits hold 2e9 particles, more than one process will ever own, and halve
//  the memory traffic of neighbour lists against 64-bit indices.
using Index = std::int32_t;

} // namespace mps
