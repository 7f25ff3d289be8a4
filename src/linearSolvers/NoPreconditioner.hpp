#pragma once

#include "linearSolvers/Preconditioner.hpp"

namespace mps {

//- M = I (`preconditioner: none`): PCG becomes plain CG, at the cost of one vector copy per
//  iteration (type CG avoids even that).
class NoPreconditioner final : public Preconditioner {
public:
    void update(const SparseMatrix&) override {}
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override { z = r; }
    std::string name() const override { return "none"; }
};

} // namespace mps
