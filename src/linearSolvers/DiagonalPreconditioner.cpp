#include "linearSolvers/DiagonalPreconditioner.hpp"

#include "linearSolvers/SparseOps.hpp"

namespace mps {

void DiagonalPreconditioner::update(const SparseMatrix& A) {
    sparseOps::diagonalPositions(A, diagonal_, "PCG(diagonal)");
    invDiagonal_.resize(A.rows());
    const double* val = A.valuePtr();
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        invDiagonal_[i] = 1.0 / val[diagonal_[i]];
    }
}

void DiagonalPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    for (Eigen::Index i = 0; i < r.size(); ++i) {
        z[i] = invDiagonal_[i] * r[i];
    }
}

namespace {

RegisterModel<Preconditioner::Registry> registerDiagonal{
    {"diagonal",
     {},
     "diagonal (Jacobi) scaling, M = diag(A)",
     [](const Dictionary&) -> std::unique_ptr<Preconditioner> {
         return std::make_unique<DiagonalPreconditioner>();
     }}};

} // namespace

} // namespace mps
