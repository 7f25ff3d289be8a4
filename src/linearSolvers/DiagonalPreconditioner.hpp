#pragma once

#include "linearSolvers/Preconditioner.hpp"

namespace mps {

//- M = diag(A) (`preconditioner: diagonal`, Jacobi scaling): z_i = r_i / A_ii.
class DiagonalPreconditioner final : public Preconditioner {
public:
    void update(const SparseMatrix& A) override;
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override;
    std::string name() const override { return "diagonal"; }

private:
    Eigen::VectorXi diagonal_;
    Eigen::VectorXd invDiagonal_;
};

} // namespace mps
