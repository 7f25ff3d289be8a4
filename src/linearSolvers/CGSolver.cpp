// Type `CG`: conjugate gradients without a preconditioner, the PCGSolver class with none (so no
// preconditioner is applied or copied).
#include "linearSolvers/PCGSolver.hpp"

namespace mps {

namespace {

RegisterModel<LinearSolver::Registry> registerCG{
    {"CG",
     {},
     "conjugate gradients without a preconditioner",
     [](const Dictionary& dict) -> std::unique_ptr<LinearSolver> {
         return std::make_unique<PCGSolver>("CG", SolverControls::read(dict), nullptr);
     }}};

} // namespace

} // namespace mps
