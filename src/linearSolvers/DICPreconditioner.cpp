#include "linearSolvers/DICPreconditioner.hpp"

#include "linearSolvers/PivotShift.hpp"
#include "linearSolvers/SparseOps.hpp"

namespace mps {

void DICPreconditioner::update(const SparseMatrix& A) {
    sparseOps::diagonalPositions(A, diagonal_, "PCG(DIC)");
    A_ = &A;
    invDiagonal_.resize(A.rows());
    shift_ = factorWithShift([&](double alpha) { return tryFactor(alpha); }, "DIC", warned_);
}

bool DICPreconditioner::tryFactor(double alpha) {
    const int n = static_cast<int>(A_->rows());
    const int* outer = A_->outerIndexPtr();
    const int* col = A_->innerIndexPtr();
    const double* val = A_->valuePtr();
    for (int i = 0; i < n; ++i) {
        // d_i = A_ii - sum_{j<i} A_ij^2 / d_j (A symmetric: row i's lower part is column i's)
        const double aii = val[diagonal_[i]] * (1.0 + alpha);
        double d = aii;
        for (int p = outer[i]; p < diagonal_[i]; ++p) {
            d -= val[p] * val[p] * invDiagonal_[col[p]];
        }
        if (!(d > pivotTolerance * aii)) {
            return false;
        }
        invDiagonal_[i] = 1.0 / d;
    }
    return true;
}

void DICPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    const int n = static_cast<int>(r.size());
    const int* outer = A_->outerIndexPtr();
    const int* col = A_->innerIndexPtr();
    const double* val = A_->valuePtr();
    // (D + L_A) u = r, forward (u stored in z)
    for (int i = 0; i < n; ++i) {
        double s = r[i];
        for (int p = outer[i]; p < diagonal_[i]; ++p) {
            s -= val[p] * z[col[p]];
        }
        z[i] = s * invDiagonal_[i];
    }
    // (D + L_A^T) z = D u, backward: z_i = u_i - (sum_{j>i} A_ij z_j) / d_i, a gather over the
    // upper part of row i (= column i of L_A^T by symmetry)
    for (int i = n - 1; i >= 0; --i) {
        double s = 0.0;
        for (int p = diagonal_[i] + 1; p < outer[i + 1]; ++p) {
            s += val[p] * z[col[p]];
        }
        z[i] -= s * invDiagonal_[i];
    }
}

namespace {

RegisterModel<Preconditioner::Registry> registerDIC{
    {"DIC",
     {},
     "OpenFOAM's diagonal incomplete Cholesky: A's own off-diagonals, modified diagonal only "
     "(= IC0 only on triangle-free stencils)",
     [](const Dictionary&) -> std::unique_ptr<Preconditioner> {
         return std::make_unique<DICPreconditioner>();
     }}};

} // namespace

} // namespace mps
