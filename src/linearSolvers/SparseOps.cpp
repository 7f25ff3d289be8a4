#include "linearSolvers/SparseOps.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps::sparseOps {

void checkSystem(const SparseMatrix& A, const Eigen::VectorXd& b, const Eigen::VectorXd& x,
                 std::string_view solver) {
    if (A.rows() != A.cols()) {
        throw Error(fmt::format("linear solver {}: the matrix is {} x {}, not square", solver,
                                A.rows(), A.cols()));
    }
    if (!A.isCompressed()) {
        throw Error(fmt::format("linear solver {}: the matrix is not compressed (call "
                                "makeCompressed() after assembly)",
                                solver));
    }
    if (b.size() != A.rows() || x.size() != A.rows()) {
        throw Error(fmt::format("linear solver {}: matrix of size {} but right-hand side of size "
                                "{} and solution of size {}",
                                solver, A.rows(), b.size(), x.size()));
    }
}

void diagonalPositions(const SparseMatrix& A, Eigen::VectorXi& positions, std::string_view solver) {
    const int* outer = A.outerIndexPtr();
    const int* col = A.innerIndexPtr();
    const double* val = A.valuePtr();
    const int n = static_cast<int>(A.rows());
    positions.resize(n);
    // In parallel: parallelFor rethrows the error of the lowest row, as a sequential scan would.
    parallelFor(static_cast<std::size_t>(n), [&](std::size_t row) {
        const int i = static_cast<int>(row);
        int diag = -1;
        for (int p = outer[i]; p < outer[i + 1]; ++p) {
            if (p > outer[i] && col[p] <= col[p - 1]) {
                throw Error(fmt::format("linear solver {}: row {} of the matrix is not sorted by "
                                        "column",
                                        solver, i));
            }
            if (col[p] == i) {
                diag = p;
            }
        }
        if (diag < 0) {
            throw Error(fmt::format("linear solver {}: row {} of the matrix has no diagonal entry",
                                    solver, i));
        }
        if (!(val[diag] > 0.0) || !std::isfinite(val[diag])) {
            throw Error(fmt::format("linear solver {0}: diagonal entry A({1}, {1}) = {2} is not "
                                    "positive, so the matrix is not positive definite",
                                    solver, i, val[diag]));
        }
        positions[i] = diag;
    });
}

} // namespace mps::sparseOps
