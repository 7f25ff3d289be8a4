#include "linearSolvers/AMGPreconditioner.hpp"

#include "LinearSolverTestSupport.hpp"
#include "PressureMatrixTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "linearSolvers/HypreSession.hpp"
#include "linearSolvers/LinearSolver.hpp"
#include "linearSolvers/PCGSolver.hpp"

#include <Eigen/Dense>
#include <cstdio>
#include <gtest/gtest.h>
#include <memory>
#include <string>
#include <vector>

using namespace mps;

namespace {

using mps::test::randomVector;
using mps::test::solverFrom;
using mps::test::tankMatrix;

std::string errorOf(const std::string& yaml) {
    return mps::test::solverErrorOf(yaml);
}

const AMGPreconditioner& amgOf(const LinearSolver& solver) {
    const auto* pcg = dynamic_cast<const PCGSolver*>(&solver);
    EXPECT_NE(pcg, nullptr);
    const auto* amg = dynamic_cast<const AMGPreconditioner*>(pcg->preconditioner());
    EXPECT_NE(amg, nullptr);
    return *amg;
}

// Every smoother and coarsening, as written in system/mpsSolution.yaml.
const std::vector<std::string> variants{
    "AMG",
    "{type: AMG, smoother: l1GaussSeidel}",
    "{type: AMG, smoother: l1Jacobi}",
    "{type: AMG, coarsening: PMIS}",
    "{type: AMG, coarsening: Falgout, interpolation: classical}",
    "{type: AMG, interpolation: standard, sweeps: 2, cycles: 2}",
    "{type: AMG, interpolation: extendedI, strongThreshold: 0.25}", // hypre's own defaults
};

class AMGPreconditionerTest : public mps::test::QuietLogTest {};

} // namespace

// The same assembled PPE system (a 40 x 30 tank: 1472 unknowns) solved by CHOLMOD, ICCG and
// PCG(AMG) in every variant, to 1e-10. As in LinearSolverTest, ||x - x*|| <= cond(A) rho ||x*||;
// cond(A) of this tank is below 1e4, so 1e-6 relative is a safe bound for every iterative
// solution.
TEST_F(AMGPreconditionerTest, SolvesTheAssembledPressureSystemLikeIC0AndCholmod) {
    const SparseMatrix A = tankMatrix(40, 30);
    ASSERT_GT(A.rows(), 1000);
    const Eigen::VectorXd b = randomVector(A.rows(), 3);
    const std::string controls = "tolerance: 1e-10, maxIter: 1000";
    Eigen::VectorXd reference = Eigen::VectorXd::Zero(A.rows());
    ASSERT_TRUE(solverFrom("{type: cholmod, " + controls + "}")->solve(A, b, reference).converged);
    Eigen::VectorXd iccg = Eigen::VectorXd::Zero(A.rows());
    const SolverPerformance ic0 =
        solverFrom("{type: PCG, preconditioner: IC0, " + controls + "}")->solve(A, b, iccg);
    ASSERT_TRUE(ic0.converged);
    EXPECT_LT((iccg - reference).norm(), 1e-6 * reference.norm());
    for (const std::string& amg : variants) {
        SCOPED_TRACE(amg);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
        const auto solver =
            solverFrom("{type: PCG, preconditioner: " + amg + ", " + controls + "}");
        const SolverPerformance perf = solver->solve(A, b, x);
        EXPECT_EQ(perf.solver, "PCG(AMG)");
        EXPECT_TRUE(perf.converged);
        EXPECT_LE(perf.finalResidual, 1e-10);
        // the reported residual is the true one (two evaluations differ by ~eps ||A|| ||x|| /
        // ||b||)
        EXPECT_NEAR(perf.finalResidual, (b - A * x).norm() / b.norm(),
                    1e-3 * perf.finalResidual + 1e-14);
        EXPECT_LT((x - reference).norm(), 1e-6 * reference.norm());
        EXPECT_LT(perf.iterations, ic0.iterations); // multigrid beats ICCG already here
        std::printf("    %-60s %3d iterations (IC0 %d)\n", amg.c_str(), perf.iterations,
                    ic0.iterations);
    }
    // Serial run without mpirun: the preconditioner started MPI itself (and finalises it at exit).
    EXPECT_TRUE(HypreSession::ownsMpi());
}

// CG needs M^-1 symmetric positive definite. M^-1 of a small tank (12 x 8: 224 unknowns, several
// levels) from its action on the unit vectors: symmetric to rounding, every eigenvalue > 0, for
// every variant (forward/backward Gauss-Seidel, l1 Gauss-Seidel, l1-Jacobi, two sweeps and
// cycles).
TEST_F(AMGPreconditionerTest, IsSymmetricPositiveDefinite) {
    const SparseMatrix A = tankMatrix(12, 8);
    const Eigen::Index n = A.rows();
    for (const std::string& amg : variants) {
        SCOPED_TRACE(amg);
        const auto solver = solverFrom("{type: PCG, preconditioner: " + amg + "}");
        auto& M = const_cast<AMGPreconditioner&>(amgOf(*solver));
        const Eigen::MatrixXd inverse = mps::test::denseInverse(M, A);
        ASSERT_EQ(inverse.rows(), n);
        EXPECT_LT((inverse - inverse.transpose()).norm(), 1e-12 * inverse.norm());
        const Eigen::MatrixXd symmetric = 0.5 * (inverse + inverse.transpose());
        const Eigen::VectorXd eigenvalues =
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(symmetric).eigenvalues();
        EXPECT_GT(eigenvalues.minCoeff(), 1e-6 * eigenvalues.maxCoeff());
    }
}

// Multigrid's point: the iteration count does not grow with N. Tanks of about 1e3, 4e3 and 1.6e4
// unknowns (the spacing halved twice), zero guess, to 1e-8. ICCG's count grows like h^-1 =
// N^1/2 (x 4 over this range); AMG's must stay within 1.5 times its smallest-N count, a bound
// ICCG fails by far (checked too, so the test is known to discriminate).
TEST_F(AMGPreconditionerTest, IterationsStayFlatAsNGrows) {
    std::vector<int> amg;
    std::vector<int> ic0;
    for (const int size : {28, 60, 124}) {
        const SparseMatrix A = tankMatrix(size, size);
        const Eigen::VectorXd b = randomVector(A.rows(), 5);
        for (auto [name, counts] : {std::pair{"AMG", &amg}, std::pair{"IC0", &ic0}}) {
            Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
            const SolverPerformance perf = solverFrom(std::string("{type: PCG, preconditioner: ") +
                                                      name + ", tolerance: 1e-8, maxIter: 1000}")
                                               ->solve(A, b, x);
            ASSERT_TRUE(perf.converged) << name << " at " << A.rows();
            counts->push_back(perf.iterations);
            std::printf("    N = %6ld  PCG(%s) %3d iterations\n", static_cast<long>(A.rows()), name,
                        perf.iterations);
        }
    }
    EXPECT_LE(amg.back(), 1.5 * amg.front());
    EXPECT_GT(ic0.back(), 1.5 * ic0.front());
    EXPECT_GT(ic0.back(), 3 * amg.back());
}

// hypre here is serial and has no OpenMP; its coarsening's random measures have a fixed seed. Two
// solver objects, and one solver used twice, give the same bits.
TEST_F(AMGPreconditionerTest, DeterministicRunToRun) {
    const SparseMatrix A = tankMatrix(40, 30);
    const Eigen::VectorXd b = randomVector(A.rows(), 9);
    const std::string yaml = "{type: PCG, preconditioner: AMG, tolerance: 1e-10}";
    const auto first = solverFrom(yaml);
    const auto second = solverFrom(yaml);
    Eigen::VectorXd x1 = Eigen::VectorXd::Zero(A.rows());
    Eigen::VectorXd x2 = Eigen::VectorXd::Zero(A.rows());
    Eigen::VectorXd x3 = Eigen::VectorXd::Zero(A.rows());
    const SolverPerformance p1 = first->solve(A, b, x1);
    const SolverPerformance p2 = second->solve(A, b, x2);
    const SolverPerformance p3 = first->solve(A, b, x3);
    EXPECT_EQ(p1.iterations, p2.iterations);
    EXPECT_EQ(p1.iterations, p3.iterations);
    EXPECT_EQ(p1.finalResidual, p2.finalResidual);
    EXPECT_EQ(x1, x2);
    EXPECT_EQ(x1, x3);
}

// A warm start from the solution of a nearby system (the previous step's pressure, as the
// pressure equation passes it) needs fewer iterations than a cold start.
TEST_F(AMGPreconditionerTest, WarmStartNeedsFewerIterations) {
    const SparseMatrix A = tankMatrix(40, 30);
    const Eigen::VectorXd b = randomVector(A.rows(), 9);
    const auto solver = solverFrom("{type: PCG, preconditioner: AMG, tolerance: 1e-8}");
    Eigen::VectorXd previous = Eigen::VectorXd::Zero(A.rows());
    ASSERT_TRUE(solver->solve(A, b, previous).converged);
    const Eigen::VectorXd next = b + 1e-3 * randomVector(A.rows(), 10);
    Eigen::VectorXd cold = Eigen::VectorXd::Zero(A.rows());
    Eigen::VectorXd warm = previous;
    const int coldIterations = solver->solve(A, next, cold).iterations;
    const int warmIterations = solver->solve(A, next, warm).iterations;
    EXPECT_LT(warmIterations, coldIterations);
}

TEST_F(AMGPreconditionerTest, DictionaryDefaultsAndMapForm) {
    const auto byName = solverFrom("{type: PCG, preconditioner: AMG}");
    const AMGPreconditioner::Settings& d = amgOf(*byName).settings();
    EXPECT_EQ(d.coarsening, AMGPreconditioner::Coarsening::HMIS);
    EXPECT_EQ(d.interpolation, AMGPreconditioner::Interpolation::direct);
    EXPECT_EQ(d.smoother, AMGPreconditioner::Smoother::symmetricGaussSeidel);
    EXPECT_EQ(d.strongThreshold, 0.3);
    EXPECT_EQ(d.sweeps, 1);
    EXPECT_EQ(d.cycles, 1);

    const auto byMap =
        solverFrom("{type: PCG, preconditioner: {type: AMG, coarsening: Falgout, interpolation: "
                   "classical, smoother: l1Jacobi, strongThreshold: 0.6, sweeps: 2, cycles: 3}}");
    const AMGPreconditioner::Settings& s = amgOf(*byMap).settings();
    EXPECT_EQ(s.coarsening, AMGPreconditioner::Coarsening::Falgout);
    EXPECT_EQ(s.interpolation, AMGPreconditioner::Interpolation::classical);
    EXPECT_EQ(s.smoother, AMGPreconditioner::Smoother::l1Jacobi);
    EXPECT_EQ(s.strongThreshold, 0.6);
    EXPECT_EQ(s.sweeps, 2);
    EXPECT_EQ(s.cycles, 3);

    // The defaults are echoed with the file, under the preconditioner's key path.
    const Dictionary dict =
        Dictionary::fromString("{type: PCG, preconditioner: AMG}", "system/mpsSolution.yaml");
    LinearSolver::New(dict);
    std::string echo;
    for (const auto& line : dict.echo()) {
        echo += line + "\n";
    }
    EXPECT_NE(echo.find("preconditioner.coarsening: HMIS (default)"), std::string::npos) << echo;
    EXPECT_NE(echo.find("preconditioner.strongThreshold: 0.3 (default)"), std::string::npos)
        << echo;

    // The map form works for the other preconditioners too (they have no coefficients).
    EXPECT_EQ(errorOf("{type: PCG, preconditioner: {type: IC0}}"), "");
}

TEST_F(AMGPreconditionerTest, BadKeysAreClearErrors) {
    const auto expectError = [](const std::string& yaml, const std::vector<std::string>& parts) {
        const std::string message = errorOf(yaml);
        ASSERT_FALSE(message.empty()) << yaml;
        for (const auto& part : parts) {
            EXPECT_NE(message.find(part), std::string::npos) << message << "\n  lacks: " << part;
        }
    };
    const std::string head = "{type: PCG, preconditioner: {type: AMG, ";
    // file:line:col, the key path, the value and what is accepted
    expectError(head + "coarsening: RS}}",
                {"system/mpsSolution.yaml:1:", "preconditioner.coarsening", "'RS'", "HMIS", "PMIS",
                 "Falgout"});
    expectError(head + "interpolation: ext+i}}", {"preconditioner.interpolation", "ext+i",
                                                  "extendedI", "standard", "classical", "direct"});
    expectError(head + "smoother: jacobi}}", {"preconditioner.smoother", "jacobi",
                                              "symmetricGaussSeidel", "l1GaussSeidel", "l1Jacobi"});
    expectError(head + "strongThreshold: 1}}", {"preconditioner.strongThreshold", "(0, 1)"});
    expectError(head + "strongThreshold: 0}}", {"preconditioner.strongThreshold", "(0, 1)"});
    expectError(head + "sweeps: 0}}", {"preconditioner.sweeps", ">= 1"});
    expectError(head + "cycles: 1.5}}", {"preconditioner.cycles", "1.5"});
    expectError(head + "smoothr: l1Jacobi}}", {"smoothr", "smoother"}); // unknown key
    expectError("{type: PCG, preconditioner: {coarsening: HMIS}}", {"preconditioner", "type"});
    expectError("{type: PCG, preconditioner: {type: ILU}}", {"ILU", "AMG", "IC0", "DIC"});
    // A coefficient given to a preconditioner that has none is an unknown key.
    expectError("{type: PCG, preconditioner: {type: IC0, sweeps: 2}}", {"sweeps"});
}

// The interface's contract for a broken matrix: an Error before hypre sees it.
TEST_F(AMGPreconditionerTest, BadMatrixIsAnError) {
    SparseMatrix A = tankMatrix(8, 6);
    A.coeffRef(3, 3) = -1.0;
    AMGPreconditioner M(AMGPreconditioner::Settings{});
    EXPECT_THROW(M.update(A), Error);
    const Eigen::VectorXd r = Eigen::VectorXd::Ones(A.rows());
    Eigen::VectorXd z(A.rows());
    EXPECT_THROW(M.apply(r, z), Error); // no hierarchy was built
}
