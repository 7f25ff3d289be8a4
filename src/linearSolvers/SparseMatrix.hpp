#pragma once

#include <Eigen/SparseCore>

namespace mps {

//- The pressure matrix: compressed sparse rows (one row per unknown particle, assembled from its
//  CSR neighbour row), so a row-wise sweep (Jacobi, matrix-vector product) streams memory.
using SparseMatrix = Eigen::SparseMatrix<double, Eigen::RowMajor>;

} // namespace mps
