#pragma once

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "linearSolvers/LinearSolver.hpp"
#include "linearSolvers/Preconditioner.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <memory>
#include <string>

namespace mps::test {

//- The fixture of the solver tests: the log is quiet while a test runs (solvers log every solve).
class QuietLogTest : public ::testing::Test {
protected:
    void SetUp() override { Log::setQuiet(true); }
    void TearDown() override { Log::setQuiet(false); }
};

//- A linear solver from its dictionary, e.g. "{type: PCG, preconditioner: AMG}"; unknown keys
//  are an error, as in a case.
inline std::unique_ptr<LinearSolver> solverFrom(const std::string& yaml) {
    const Dictionary dict = Dictionary::fromString(yaml, "system/mpsSolution.yaml");
    auto solver = LinearSolver::New(dict);
    dict.checkUnknownKeys();
    return solver;
}

//- The message of the error solverFrom(yaml) throws, "" if it throws none.
inline std::string solverErrorOf(const std::string& yaml) {
    try {
        solverFrom(yaml);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

//- M^-1 of a preconditioner updated for A, as a dense matrix (from M^-1 applied to the unit
//  vectors).
inline Eigen::MatrixXd denseInverse(Preconditioner& M, const SparseMatrix& A) {
    M.update(A);
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd inverse(n, n);
    Eigen::VectorXd e = Eigen::VectorXd::Zero(n);
    Eigen::VectorXd z(n);
    for (Eigen::Index k = 0; k < n; ++k) {
        e[k] = 1.0;
        M.apply(e, z);
        inverse.col(k) = z;
        e[k] = 0.0;
    }
    return inverse;
}

} // namespace mps::test
