#include "LinearSolverTestSupport.hpp"
#include "PressureMatrixTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "linearSolvers/Aggregation.hpp"
#include "linearSolvers/ChebyshevSmoother.hpp"
#include "linearSolvers/CsrMatrix.hpp"
#include "linearSolvers/LinearSolver.hpp"
#include "linearSolvers/PCGSolver.hpp"
#include "linearSolvers/SmoothedAggregationPreconditioner.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <gtest/gtest.h>
#include <random>
#include <string>
#include <utility>
#include <vector>

using namespace mps;

namespace {

using mps::test::randomVector;
using mps::test::solverFrom;
using mps::test::tankMatrix;

const SmoothedAggregationPreconditioner& saOf(const LinearSolver& solver) {
    const auto* pcg = dynamic_cast<const PCGSolver*>(&solver);
    EXPECT_NE(pcg, nullptr);
    const auto* sa = dynamic_cast<const SmoothedAggregationPreconditioner*>(pcg->preconditioner());
    EXPECT_NE(sa, nullptr);
    return *sa;
}

// A random sparse matrix (about `density` of its entries nonzero), values in (-1, 1).
SparseMatrix randomSparse(int rows, int cols, double density, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<Eigen::Triplet<double>> entries;
    for (int i = 0; i < rows; ++i) {
        for (int j = 0; j < cols; ++j) {
            if (u(rng) < density) {
                entries.emplace_back(i, j, 2.0 * u(rng) - 1.0);
            }
        }
    }
    SparseMatrix M(rows, cols);
    M.setFromTriplets(entries.begin(), entries.end());
    M.makeCompressed();
    return M;
}

Eigen::MatrixXd denseOf(const CsrMatrix& M) {
    Eigen::MatrixXd D = Eigen::MatrixXd::Zero(M.rows, M.cols);
    for (int i = 0; i < M.rows; ++i) {
        for (int p = M.outer[static_cast<std::size_t>(i)];
             p < M.outer[static_cast<std::size_t>(i) + 1]; ++p) {
            D(i, M.col[static_cast<std::size_t>(p)]) += M.val[static_cast<std::size_t>(p)];
        }
    }
    return D;
}

// M^-1 formed column by column: symmetric to 1e-12 and positive definite, as CG needs.
void expectSymmetricPositiveDefinite(const Eigen::MatrixXd& inverse) {
    EXPECT_LT((inverse - inverse.transpose()).norm(), 1e-12 * inverse.norm());
    const Eigen::VectorXd eigenvalues =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (inverse + inverse.transpose()))
            .eigenvalues();
    EXPECT_GT(eigenvalues.minCoeff(), 1e-6 * eigenvalues.maxCoeff());
}

class SmoothedAggregationTest : public mps::test::QuietLogTest {};

} // namespace

// The sparse kernels against Eigen's dense products: C = X Y (rows above the parallel threshold,
// so the threaded path runs) and X^T, with sorted columns in every row.
TEST_F(SmoothedAggregationTest, SparseProductAndTransposeMatchDenseOnes) {
    const SparseMatrix X = randomSparse(2500, 300, 0.02, 1);
    const SparseMatrix Y = randomSparse(300, 200, 0.05, 2);
    CsrMatrix C;
    ProductScratch scratch;
    multiply(CsrView::of(X), CsrView::of(Y), C, scratch);
    EXPECT_LT((denseOf(C) - Eigen::MatrixXd(X) * Eigen::MatrixXd(Y)).norm(), 1e-12);
    CsrMatrix T;
    transpose(CsrView::of(X), T);
    EXPECT_EQ((denseOf(T) - Eigen::MatrixXd(X).transpose()).norm(), 0.0);
    for (const CsrMatrix* M : {&C, &T}) {
        for (int i = 0; i < M->rows; ++i) {
            for (int p = M->outer[static_cast<std::size_t>(i)] + 1;
                 p < M->outer[static_cast<std::size_t>(i) + 1]; ++p) {
                ASSERT_LT(M->col[static_cast<std::size_t>(p) - 1],
                          M->col[static_cast<std::size_t>(p)]);
            }
        }
    }
}

// The kept setup's renumbering kernels against dense selections: rows picked (-1: an empty
// row) and columns renamed (-1: dropped), increasing, so rows stay sorted.
TEST_F(SmoothedAggregationTest, GatherRowsAndRenumberColumnsMatchDenseSelections) {
    const SparseMatrix X = randomSparse(40, 30, 0.2, 3);
    const Eigen::MatrixXd dense(X);
    const std::vector<std::int32_t> rowOf = {5, -1, 0, 39, 7, -1, 12};
    CsrMatrix rows;
    gatherRows(CsrView::of(X), rowOf, rows);
    ASSERT_EQ(rows.rows, 7);
    ASSERT_EQ(rows.cols, 30);
    const Eigen::MatrixXd gathered = denseOf(rows);
    for (std::size_t i = 0; i < rowOf.size(); ++i) {
        const Eigen::VectorXd expected = rowOf[i] < 0 ? Eigen::VectorXd::Zero(30).eval()
                                                      : dense.row(rowOf[i]).transpose().eval();
        EXPECT_EQ((gathered.row(static_cast<Eigen::Index>(i)).transpose() - expected).norm(), 0.0);
    }
    std::vector<std::int32_t> newColumn(30, -1);
    int columns = 0;
    for (int c = 0; c < 30; c += 3) {
        newColumn[static_cast<std::size_t>(c)] = columns++;
    }
    CsrMatrix renamed;
    renumberColumns(CsrView::of(X), newColumn, columns, renamed);
    ASSERT_EQ(renamed.cols, columns);
    const Eigen::MatrixXd kept = denseOf(renamed);
    for (int c = 0; c < 30; c += 3) {
        EXPECT_EQ((kept.col(newColumn[static_cast<std::size_t>(c)]) - dense.col(c)).norm(), 0.0);
    }
    EXPECT_EQ(renamed.nonZeros(), static_cast<int>((kept.array() != 0.0).count()));
}

// Every unknown in exactly one aggregate, aggregates about 3 x 3 on the tank's lattice (the
// default threshold keeps the eight nearest neighbours), and the smoothed prolongator keeps the
// constant wherever A's row sums to zero (the filtered matrix keeps A's row sums).
TEST_F(SmoothedAggregationTest, AggregatesCoverTheUnknownsAndTheProlongatorKeepsConstants) {
    const SparseMatrix A = tankMatrix(40, 30);
    const CsrView view = CsrView::of(A);
    std::vector<double> diagonal(static_cast<std::size_t>(A.rows()));
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        diagonal[static_cast<std::size_t>(i)] = A.coeff(i, i);
    }
    Aggregation aggregation;
    CsrMatrix filtered;
    aggregation.build(view, diagonal, SmoothedAggregationPreconditioner::Settings{}.strongThreshold,
                      filtered);
    std::vector<int> size(static_cast<std::size_t>(aggregation.aggregates), 0);
    for (const int a : aggregation.aggregateOf) {
        ASSERT_GE(a, 0);
        ASSERT_LT(a, aggregation.aggregates);
        ++size[static_cast<std::size_t>(a)];
    }
    for (const int s : size) {
        EXPECT_GE(s, 1);
    }
    const double ratio = static_cast<double>(A.rows()) / aggregation.aggregates;
    std::printf("    %ld unknowns, %d aggregates (%.1f per aggregate)\n",
                static_cast<long>(A.rows()), aggregation.aggregates, ratio);
    EXPECT_GT(ratio, 5.0);
    EXPECT_LT(ratio, 12.0);
    // A_F's row sums are A's.
    const Eigen::MatrixXd F = denseOf(filtered);
    const Eigen::VectorXd rowSums = Eigen::MatrixXd(A).rowwise().sum();
    EXPECT_LT((F.rowwise().sum() - rowSums).cwiseAbs().maxCoeff(), 1e-12 * A.coeff(0, 0) * 40);

    CsrMatrix tentative;
    CsrMatrix P;
    std::vector<double> work;
    ProductScratch scratch;
    aggregation.prolongator(filtered, tentative, P, work, scratch);
    ASSERT_EQ(P.rows, A.rows());
    ASSERT_EQ(P.cols, aggregation.aggregates);
    std::printf("    prolongator: %.1f entries per row (A: %.1f, A_F: %.1f)\n",
                double(P.nonZeros()) / P.rows, double(A.nonZeros()) / A.rows(),
                double(filtered.nonZeros()) / filtered.rows);
    const Eigen::VectorXd constant = denseOf(P).rowwise().sum();
    int interior = 0;
    for (Eigen::Index i = 0; i < A.rows(); ++i) {
        if (std::abs(rowSums[i]) < 1e-12 * A.coeff(i, i)) {
            ++interior;
            EXPECT_NEAR(constant[i], 1.0, 1e-12) << "row " << i;
        }
    }
    EXPECT_GT(interior, A.rows() / 3);
}

// The Lanczos estimate of lambda_max(D^-1 A) is a lower bound, within 5% after ten steps and 8%
// after six (the preconditioner's) on the tank's matrix, and
// the smoother multiplies an eigenvector's error by its Chebyshev polynomial: |q| below the
// bound 1 / T_k(sigma) on the interval, so the smoother contracts what the coarse level cannot
// see.
TEST_F(SmoothedAggregationTest, ChebyshevSmootherAppliesItsPolynomial) {
    const SparseMatrix A = tankMatrix(12, 8);
    const Eigen::Index n = A.rows();
    const Eigen::VectorXd d = Eigen::MatrixXd(A).diagonal();
    const Eigen::VectorXd s = d.cwiseSqrt().cwiseInverse();
    const Eigen::MatrixXd scaled = s.asDiagonal() * Eigen::MatrixXd(A) * s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(scaled);
    const double lambdaMax = eigen.eigenvalues().maxCoeff();
    std::vector<double> invDiagonal(static_cast<std::size_t>(n));
    for (Eigen::Index i = 0; i < n; ++i) {
        invDiagonal[static_cast<std::size_t>(i)] = 1.0 / d[i];
    }
    std::vector<double> work;
    const double estimate = largestEigenvalueOfJacobi(CsrView::of(A), invDiagonal, 10, work);
    EXPECT_LE(estimate, lambdaMax * (1.0 + 1e-12));
    EXPECT_GT(estimate, 0.95 * lambdaMax);
    const double sixSteps = largestEigenvalueOfJacobi(CsrView::of(A), invDiagonal, 6, work);
    EXPECT_LE(sixSteps, estimate);
    EXPECT_GT(sixSteps, 0.92 * lambdaMax);

    for (const auto& [degree, ratio] : {std::pair{1, 4.0}, {2, 4.0}, {3, 4.0}, {2, 20.0}}) {
        ChebyshevSmoother smoother;
        smoother.upper = 1.1 * lambdaMax;
        smoother.degree = degree;
        smoother.ratio = ratio;
        const double lower = smoother.upper / smoother.ratio;
        const double sigma = (smoother.upper + lower) / (smoother.upper - lower);
        const double bound = 1.0 / std::cosh(degree * std::acosh(sigma)); // 1 / T_k(sigma)
        for (Eigen::Index k = 0; k < n; k += 7) {
            const double lambda = eigen.eigenvalues()[k];
            const Eigen::VectorXd exact = s.asDiagonal() * eigen.eigenvectors().col(k);
            const Eigen::VectorXd b = A * exact;
            std::vector<double> x(static_cast<std::size_t>(n), 0.0);
            std::vector<double> r(static_cast<std::size_t>(n));
            std::vector<double> dir(static_cast<std::size_t>(n));
            std::vector<double> next(static_cast<std::size_t>(n));
            smoother.smooth(CsrView::of(A), invDiagonal, b.data(), x.data(), true, true, r.data(),
                            dir.data(), next.data());
            // r is the residual of the smoothed x
            const Eigen::VectorXd smoothed = Eigen::Map<Eigen::VectorXd>(x.data(), n);
            EXPECT_LT((Eigen::Map<Eigen::VectorXd>(r.data(), n) - (b - A * smoothed)).norm(),
                      1e-12 * b.norm());
            const Eigen::VectorXd error = exact - smoothed;
            const double q = error.dot(exact) / exact.squaredNorm();
            EXPECT_LT((error - q * exact).norm(), 1e-10 * exact.norm()) << "an eigenvector";
            if (lambda >= lower) {
                EXPECT_LE(std::abs(q), bound * (1.0 + 1e-9)) << "degree " << degree;
            }
            EXPECT_LT(std::abs(q), 1.0 + 1e-12);
            // From that x (a nonzero start, as after a coarse correction) the same polynomial
            // again: the error becomes q^2 times the eigenvector.
            smoother.smooth(CsrView::of(A), invDiagonal, b.data(), x.data(), false, false, r.data(),
                            dir.data(), next.data());
            const Eigen::VectorXd twice = exact - Eigen::Map<Eigen::VectorXd>(x.data(), n);
            EXPECT_LT((twice - q * q * exact).norm(), 1e-10 * exact.norm());
        }
    }
}

// CG needs M^-1 symmetric positive definite: M^-1 of a small tank from its action on the unit
// vectors, with a coarse size that makes several levels, at Chebyshev degrees 1 to 3.
TEST_F(SmoothedAggregationTest, IsSymmetricPositiveDefinite) {
    const SparseMatrix A = tankMatrix(12, 8);
    for (const std::string coeffs : {"degree: 1", "degree: 2", "degree: 3"}) {
        SCOPED_TRACE(coeffs);
        SmoothedAggregationPreconditioner M(SmoothedAggregationPreconditioner::Settings::read(
            Dictionary::fromString("{coarseSize: 4, " + coeffs + "}", "test")));
        const Eigen::MatrixXd inverse = mps::test::denseInverse(M, A);
        EXPECT_GE(M.levels(), 3);
        expectSymmetricPositiveDefinite(inverse);
    }
}

// The assembled PPE system of a 40 x 30 tank solved by PCG with it, to 1e-10: CHOLMOD's answer
// (1e-6 relative is safe for cond(A) < 1e4, as in AMGPreconditionerTest), in fewer iterations
// than ICCG.
TEST_F(SmoothedAggregationTest, SolvesTheAssembledPressureSystemLikeCholmod) {
    const SparseMatrix A = tankMatrix(40, 30);
    const Eigen::VectorXd b = randomVector(A.rows(), 3);
    const std::string controls = "tolerance: 1e-10, maxIter: 1000";
    Eigen::VectorXd reference = Eigen::VectorXd::Zero(A.rows());
    ASSERT_TRUE(solverFrom("{type: cholmod, " + controls + "}")->solve(A, b, reference).converged);
    Eigen::VectorXd iccg = Eigen::VectorXd::Zero(A.rows());
    const SolverPerformance ic0 =
        solverFrom("{type: PCG, preconditioner: IC0, " + controls + "}")->solve(A, b, iccg);
    const auto solver =
        solverFrom("{type: PCG, preconditioner: smoothedAggregation, " + controls + "}");
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const SolverPerformance perf = solver->solve(A, b, x);
    EXPECT_EQ(perf.solver, "PCG(smoothedAggregation)");
    EXPECT_TRUE(perf.converged);
    EXPECT_LE(perf.finalResidual, 1e-10);
    EXPECT_LT((x - reference).norm(), 1e-6 * reference.norm());
    EXPECT_LT(perf.iterations, ic0.iterations);
    const auto& sa = saOf(*solver);
    std::printf("    %d iterations (IC0 %d), %d levels, operator complexity %.2f\n",
                perf.iterations, ic0.iterations, sa.levels(), sa.operatorComplexity());
    EXPECT_GE(sa.levels(), 2);
}

// Multigrid's point: tanks of about 1e3, 4e3 and 1.6e4 unknowns, zero guess, to 1e-8: the
// count stays within 1.5 times its smallest-N value (ICCG's grows like N^1/2; AMGPreconditioner's
// test shows the bound discriminates).
TEST_F(SmoothedAggregationTest, IterationsStayFlatAsNGrows) {
    std::vector<int> counts;
    for (const int size : {28, 60, 124}) {
        const SparseMatrix A = tankMatrix(size, size);
        const Eigen::VectorXd b = randomVector(A.rows(), 5);
        Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
        const auto solver = solverFrom(
            "{type: PCG, preconditioner: smoothedAggregation, tolerance: 1e-8, maxIter: 1000}");
        const SolverPerformance perf = solver->solve(A, b, x);
        ASSERT_TRUE(perf.converged) << A.rows();
        counts.push_back(perf.iterations);
        std::printf("    N = %6ld  %3d iterations, %d levels\n", static_cast<long>(A.rows()),
                    perf.iterations, saOf(*solver).levels());
    }
    EXPECT_LE(counts.back(), 1.5 * counts.front());
}

// Its loops are row-wise and its sums deterministicSum's: one thread and two give the same bits
// (a system above the parallel threshold, so two threads do split the loops).
TEST_F(SmoothedAggregationTest, SameBitsOnOneAndTwoThreads) {
    const SparseMatrix A = tankMatrix(70, 60);
    ASSERT_GT(A.rows(), 2 * static_cast<Eigen::Index>(parallelThreshold));
    const Eigen::VectorXd b = randomVector(A.rows(), 9);
    const int threads = threadCount();
    std::vector<Eigen::VectorXd> x;
    std::vector<SolverPerformance> perf;
    for (const int t : {1, 2}) {
        setThreadCount(t);
        const auto solver = solverFrom("{type: PCG, preconditioner: smoothedAggregation}");
        x.push_back(Eigen::VectorXd::Zero(A.rows()));
        perf.push_back(solver->solve(A, b, x.back()));
    }
    setThreadCount(threads);
    EXPECT_TRUE(perf[0].converged);
    EXPECT_EQ(perf[0].iterations, perf[1].iterations);
    EXPECT_EQ(perf[0].finalResidual, perf[1].finalResidual);
    EXPECT_EQ(x[0], x[1]);
}

TEST_F(SmoothedAggregationTest, DictionaryDefaultsMapFormAndBadKeys) {
    const auto byName = solverFrom("{type: PCG, preconditioner: smoothedAggregation}");
    const auto& d = saOf(*byName).settings();
    EXPECT_EQ(d.strongThreshold, 0.05);
    EXPECT_EQ(d.degree, 1);
    EXPECT_EQ(d.eigenvalueRatio, 4.0);
    EXPECT_EQ(d.coarseSize, 200);
    EXPECT_EQ(d.maxLevels, 12);
    EXPECT_EQ(d.setupInterval, 3);
    const auto byMap =
        solverFrom("{type: PCG, preconditioner: {type: smoothedAggregation, "
                   "strongThreshold: 0.1, degree: 3, eigenvalueRatio: 10, coarseSize: 50, "
                   "maxLevels: 4, setupInterval: 5}}");
    const auto& s = saOf(*byMap).settings();
    EXPECT_EQ(s.strongThreshold, 0.1);
    EXPECT_EQ(s.degree, 3);
    EXPECT_EQ(s.eigenvalueRatio, 10.0);
    EXPECT_EQ(s.coarseSize, 50);
    EXPECT_EQ(s.maxLevels, 4);
    EXPECT_EQ(s.setupInterval, 5);

    const auto expectError = [](const std::string& coeffs, const std::vector<std::string>& parts) {
        const std::string message = mps::test::solverErrorOf(
            "{type: PCG, preconditioner: {type: smoothedAggregation, " + coeffs + "}}");
        ASSERT_FALSE(message.empty()) << coeffs;
        for (const auto& part : parts) {
            EXPECT_NE(message.find(part), std::string::npos) << message << "\n  lacks: " << part;
        }
    };
    expectError("strongThreshold: 0",
                {"system/mpsSolution.yaml:1:", "preconditioner.strongThreshold", "(0, 1)"});
    expectError("strongThreshold: 1", {"preconditioner.strongThreshold", "(0, 1)"});
    expectError("degree: 0", {"preconditioner.degree", ">= 1"});
    expectError("coarseSize: 0", {"preconditioner.coarseSize", ">= 1"});
    expectError("eigenvalueRatio: 1", {"preconditioner.eigenvalueRatio", "> 1"});
    expectError("setupInterval: 0", {"preconditioner.setupInterval", ">= 1"});
    expectError("maxLevels: 2.5", {"preconditioner.maxLevels", "2.5"});
    expectError("degre: 2", {"degre", "degree"});
}

// A system at or below coarseSize is one level, solved exactly: PCG converges in one iteration
// (a 1 x 1 system too).
TEST_F(SmoothedAggregationTest, SmallSystemIsOneExactLevel) {
    const SparseMatrix A = tankMatrix(6, 4);
    ASSERT_LT(A.rows(), 200);
    const Eigen::VectorXd b = randomVector(A.rows(), 4);
    const auto solver = solverFrom("{type: PCG, preconditioner: smoothedAggregation}");
    Eigen::VectorXd x = Eigen::VectorXd::Zero(A.rows());
    const SolverPerformance perf = solver->solve(A, b, x);
    EXPECT_EQ(saOf(*solver).levels(), 1);
    EXPECT_TRUE(perf.converged);
    EXPECT_EQ(perf.iterations, 1);

    SparseMatrix one(1, 1);
    one.insert(0, 0) = 2.0;
    one.makeCompressed();
    Eigen::VectorXd y = Eigen::VectorXd::Zero(1);
    EXPECT_TRUE(solver->solve(one, Eigen::VectorXd::Constant(1, 3.0), y).converged);
    EXPECT_DOUBLE_EQ(y[0], 1.5);
}

// A broken matrix is an Error before any level is built; so is an apply without an update.
TEST_F(SmoothedAggregationTest, BadMatrixAndApplyBeforeUpdateAreErrors) {
    SmoothedAggregationPreconditioner M(SmoothedAggregationPreconditioner::Settings{});
    const SparseMatrix good = tankMatrix(8, 6);
    const Eigen::VectorXd r = Eigen::VectorXd::Ones(good.rows());
    Eigen::VectorXd z(good.rows());
    EXPECT_THROW(M.apply(r, z), Error);
    SparseMatrix bad = good;
    bad.coeffRef(3, 3) = -1.0;
    EXPECT_THROW(M.update(bad), Error);
    EXPECT_THROW(M.apply(r, z), Error);
}

namespace {

// The rows and columns `keep` of A with each off-diagonal entry changed by up to `change` of
// itself, symmetrically, and the diagonal by as much, so that row sums stay (still SPD): the
// matrix of a later step, the particles moved, whose unknowns are the particles `keep` of A's.
SparseMatrix principal(const SparseMatrix& A, const std::vector<Index>& keep, double change) {
    std::vector<int> at(static_cast<std::size_t>(A.rows()), -1);
    for (std::size_t k = 0; k < keep.size(); ++k) {
        at[static_cast<std::size_t>(keep[k])] = static_cast<int>(k);
    }
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> diagonal(keep.size(), 0.0);
    for (int i = 0; i < A.outerSize(); ++i) {
        for (SparseMatrix::InnerIterator it(A, i); it; ++it) {
            const int r = at[static_cast<std::size_t>(it.row())];
            const int c = at[static_cast<std::size_t>(it.col())];
            if (r < 0 || c < 0) {
                continue;
            }
            if (r == c) {
                diagonal[static_cast<std::size_t>(r)] += it.value();
                continue;
            }
            const double delta = change * std::sin(static_cast<double>(it.row() + it.col()));
            entries.emplace_back(r, c, it.value() * (1.0 + delta));
            diagonal[static_cast<std::size_t>(r)] -= it.value() * delta;
        }
    }
    for (std::size_t k = 0; k < keep.size(); ++k) {
        entries.emplace_back(static_cast<int>(k), static_cast<int>(k), diagonal[k]);
    }
    SparseMatrix M(static_cast<Eigen::Index>(keep.size()), static_cast<Eigen::Index>(keep.size()));
    M.setFromTriplets(entries.begin(), entries.end());
    M.makeCompressed();
    return M;
}

// The particles 0..n-1 but every `stride`-th from `first` on.
std::vector<Index> allBut(Index n, Index first, Index stride) {
    std::vector<Index> keep;
    for (Index i = 0; i < n; ++i) {
        if (i < first || (i - first) % stride != 0) {
            keep.push_back(i);
        }
    }
    return keep;
}

} // namespace

// setupInterval 3: the second and third solves of the same particles keep the first setup's
// coarse levels, though their matrices differ and particles joined and left the unknowns (as the
// free surface moves); the answers are CHOLMOD's, the preconditioner stays SPD, and the fourth
// solve builds anew. Another layout, a missing identity or a written time build anew too.
TEST_F(SmoothedAggregationTest, KeptSetupServesLaterMatricesOfTheSameParticles) {
    const SparseMatrix A = tankMatrix(40, 30);
    const auto n = static_cast<Index>(A.rows());
    const std::vector<Index> first = allBut(n, 5, 151);   // 1 in 151 unknowns on the surface
    const std::vector<Index> second = allBut(n, 50, 167); // other ones
    const std::vector<SparseMatrix> steps = {principal(A, first, 0.0), principal(A, second, 0.1),
                                             principal(A, first, 0.2)};
    const std::vector<const std::vector<Index>*> particles = {&first, &second, &first};
    const auto solver = solverFrom("{type: PCG, preconditioner: {type: smoothedAggregation, "
                                   "setupInterval: 3}, tolerance: 1e-10, maxIter: 200}");
    const auto& sa = saOf(*solver);
    const auto solve = [&](std::size_t s, std::uint64_t layout) {
        solver->identifyUnknowns({*particles[s], layout, static_cast<std::size_t>(n)});
        const Eigen::VectorXd b = randomVector(steps[s].rows(), 7 + static_cast<unsigned>(s));
        Eigen::VectorXd x = Eigen::VectorXd::Zero(steps[s].rows());
        const SolverPerformance perf = solver->solve(steps[s], b, x);
        Eigen::VectorXd reference = Eigen::VectorXd::Zero(steps[s].rows());
        solverFrom("{type: cholmod}")->solve(steps[s], b, reference);
        EXPECT_TRUE(perf.converged) << s;
        EXPECT_LT((x - reference).norm(), 1e-6 * reference.norm()) << s;
        return perf.iterations;
    };
    const int fresh = solve(0, 1);
    EXPECT_EQ(sa.setups(), 1);
    const int kept = solve(1, 1);
    solve(2, 1);
    EXPECT_EQ(sa.setups(), 1);
    std::printf("    %d iterations on a new setup, %d on the kept one\n", fresh, kept);
    EXPECT_LE(kept, 2 * fresh);
    solve(1, 1);
    EXPECT_EQ(sa.setups(), 2) << "three solves on a setup, then a new one";
    solve(0, 2);
    EXPECT_EQ(sa.setups(), 3) << "another layout";
    solver->dropKeptSetup();
    solve(1, 2);
    EXPECT_EQ(sa.setups(), 4) << "a written time";
    const Eigen::VectorXd b = randomVector(steps[0].rows(), 3);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(steps[0].rows());
    solver->solve(steps[0], b, x);
    EXPECT_EQ(sa.setups(), 5) << "a solve without identity";

    // Too many unknowns came and went (1 in 10): a new setup.
    solve(0, 3);
    const std::vector<Index> many = allBut(n, 0, 10);
    const SparseMatrix changed = principal(A, many, 0.0);
    solver->identifyUnknowns({many, 3, static_cast<std::size_t>(n)});
    Eigen::VectorXd y = Eigen::VectorXd::Zero(changed.rows());
    EXPECT_TRUE(solver->solve(changed, randomVector(changed.rows(), 4), y).converged);
    EXPECT_EQ(sa.setups(), 7);

    // An identity that gives two unknowns one particle is none to map by: a new setup.
    solve(0, 4);
    std::vector<Index> twice = first;
    twice[1] = twice[0];
    solver->identifyUnknowns({twice, 4, static_cast<std::size_t>(n)});
    Eigen::VectorXd z = Eigen::VectorXd::Zero(steps[0].rows());
    EXPECT_TRUE(solver->solve(steps[0], randomVector(steps[0].rows(), 5), z).converged);
    EXPECT_EQ(sa.setups(), 9);
}

// The kept setup's preconditioner for the later matrix is symmetric positive definite (the
// V-cycle with the new finest matrix and the kept coarse levels), as CG needs.
TEST_F(SmoothedAggregationTest, KeptSetupIsSymmetricPositiveDefinite) {
    const SparseMatrix A = tankMatrix(12, 8);
    const auto n = static_cast<Index>(A.rows());
    const std::vector<Index> first = allBut(n, 20, n); // particle 20 on the surface
    const std::vector<Index> second = allBut(n, n, 1); // and then not: no coarse correction
    SmoothedAggregationPreconditioner M(SmoothedAggregationPreconditioner::Settings::read(
        Dictionary::fromString("{coarseSize: 4, setupInterval: 2}", "test")));
    M.identify({first, 1, static_cast<std::size_t>(n)});
    M.update(principal(A, first, 0.0));
    const SparseMatrix later = principal(A, second, 0.2);
    M.identify({second, 1, static_cast<std::size_t>(n)});
    const Eigen::MatrixXd inverse = mps::test::denseInverse(M, later);
    EXPECT_EQ(M.setups(), 1);
    EXPECT_GE(M.levels(), 3);
    expectSymmetricPositiveDefinite(inverse);
}

// A kept setup whose solve took more than twice the iterations of the setup's own (and 2 more)
// is not kept for the next: a matrix far from the setup's (here the diagonal raised by 30%, as a
// compressibility term would at a much shorter time step) builds anew before the interval ends.
TEST_F(SmoothedAggregationTest, KeptSetupThatNoLongerServesIsRebuilt) {
    const SparseMatrix A = tankMatrix(40, 30);
    const auto n = static_cast<Index>(A.rows());
    const std::vector<Index> all = allBut(n, n, 1);
    SparseMatrix scaled = A;
    for (Index i = 0; i < n; ++i) {
        scaled.coeffRef(i, i) *= 1.3;
    }
    const SparseMatrix& far = scaled;
    const auto solver = solverFrom("{type: PCG, preconditioner: {type: smoothedAggregation, "
                                   "setupInterval: 10}, tolerance: 1e-10, maxIter: 200}");
    const auto& sa = saOf(*solver);
    std::vector<int> iterations;
    for (const SparseMatrix* M : {&A, &far, &far}) {
        solver->identifyUnknowns({all, 1, static_cast<std::size_t>(n)});
        Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
        const SolverPerformance perf = solver->solve(*M, randomVector(n, 11), x);
        EXPECT_TRUE(perf.converged);
        iterations.push_back(perf.iterations);
    }
    std::printf("    %d iterations on the setup, %d on the kept one, %d on the new one\n",
                iterations[0], iterations[1], iterations[2]);
    EXPECT_GT(iterations[1], 2 * iterations[0] + 2);
    EXPECT_EQ(sa.setups(), 2);
    EXPECT_LE(iterations[2], iterations[0] + 2);
}
