#include "linearSolvers/SmoothedAggregationPreconditioner.hpp"

#include "core/Error.hpp"
#include "core/GrowingStorage.hpp"
#include "core/Parallel.hpp"
#include "linearSolvers/SparseOps.hpp"

#include <fmt/core.h>

namespace mps {

namespace {

// The widening of the Lanczos estimate for the Chebyshev bound (a lower bound of the largest
// eigenvalue, 5-8% low after lanczosBoundSteps steps on the MPS matrices) to an upper one.
constexpr double boundMargin = 1.1;
// A level that aggregates fewer rows than this into each coarse unknown ends the hierarchy: its
// coarse level would cost about as much as itself.
constexpr double stalledCoarsening = 0.9;

} // namespace

SmoothedAggregationPreconditioner::Settings
SmoothedAggregationPreconditioner::Settings::read(const Dictionary& coeffs) {
    Settings s;
    s.strongThreshold =
        coeffs.getOrDefault("strongThreshold", s.strongThreshold, Range{0.0, 1.0, true, true});
    s.degree = coeffs.getIntOrDefault("degree", s.degree, Range::atLeast(1));
    s.eigenvalueRatio =
        coeffs.getOrDefault("eigenvalueRatio", s.eigenvalueRatio, Range::above(1.0));
    s.coarseSize = coeffs.getIntOrDefault("coarseSize", s.coarseSize, Range::atLeast(1));
    s.maxLevels = coeffs.getIntOrDefault("maxLevels", s.maxLevels, Range::atLeast(1));
    return s;
}

SmoothedAggregationPreconditioner::SmoothedAggregationPreconditioner(const Settings& settings)
    : settings_(settings) {}

SmoothedAggregationPreconditioner::~SmoothedAggregationPreconditioner() = default;

void SmoothedAggregationPreconditioner::update(const SparseMatrix& A) {
    levelCount_ = 0;
    coarsest_.reset();
    sparseOps::diagonalPositions(A, diagonalPositions_, "PCG(smoothedAggregation)");
    for (std::size_t l = 0;; ++l) {
        if (levels_.size() <= l) {
            levels_.emplace_back();
        }
        Level& level = levels_[l];
        level.A = l == 0 ? CsrView::of(A) : level.owned.view();
        const CsrView& M = level.A;
        const auto n = static_cast<std::size_t>(M.rows);
        if (l == 0) { // the positions diagonalPositions found (and checked)
            level.diagonal.resize(n);
            parallelFor(n, [&](std::size_t i) {
                level.diagonal[i] = M.val[diagonalPositions_[static_cast<Eigen::Index>(i)]];
            });
        } else {
            diagonalOf(M, level.diagonal);
        }
        level.invDiagonal.resize(n);
        parallelFor(n, [&](std::size_t i) {
            const double a = level.diagonal[i];
            level.invDiagonal[i] = a > 0.0 ? 1.0 / a : 0.0;
        });
        for (std::size_t i = 0; i < n; ++i) {
            if (!(level.diagonal[i] > 0.0)) {
                throw Error(fmt::format("PCG(smoothedAggregation): the coarse matrix of level {} "
                                        "has a non-positive diagonal at row {} ({}): the "
                                        "pressure matrix is not positive definite",
                                        l, i, level.diagonal[i]));
            }
        }
        level.b.resize(n);
        level.x.resize(n);
        level.r.resize(n);
        level.d.resize(n);
        level.next.resize(n);
        levelCount_ = l + 1;
        const bool last = static_cast<int>(n) <= settings_.coarseSize ||
                          static_cast<int>(l) + 1 >= settings_.maxLevels;
        if (!last) {
            level.aggregation.build(M, level.diagonal, settings_.strongThreshold, filtered_);
        }
        if (last || level.aggregation.aggregates == 0 ||
            level.aggregation.aggregates > stalledCoarsening * static_cast<double>(n)) {
            factorCoarsest(M);
            return;
        }
        if (l == 0) {
            resizeWithSlack(fineValues_, static_cast<std::size_t>(M.outer[M.rows]));
            parallelFor(n, [&](std::size_t i) {
                for (int p = M.outer[i]; p < M.outer[i + 1]; ++p) {
                    fineValues_[static_cast<std::size_t>(p)] = static_cast<float>(M.val[p]);
                }
            });
        }
        level.smoother.degree = settings_.degree;
        level.smoother.ratio = settings_.eigenvalueRatio;
        level.smoother.upper =
            boundMargin *
            (l == 0 ? largestEigenvalueOfJacobi(fineView(M), level.invDiagonal, lanczosBoundSteps,
                                                work_)
                    : largestEigenvalueOfJacobi(M, level.invDiagonal, lanczosBoundSteps, work_));
        level.aggregation.prolongator(filtered_, tentative_, level.P, work_, scratch_);
        transpose(level.P.view(), level.R);
        multiply(M, level.P.view(), product_, scratch_);
        if (levels_.size() <= l + 1) {
            levels_.emplace_back(); // may move the levels: take no reference across it
        }
        multiply(levels_[l].R.view(), product_.view(), levels_[l + 1].owned, scratch_);
    }
}

BasicCsrView<float> SmoothedAggregationPreconditioner::fineView(const CsrView& A) const {
    return {A.outer, A.col, fineValues_.data(), A.rows, A.cols};
}

void SmoothedAggregationPreconditioner::factorCoarsest(const CsrView& A) {
    // A is symmetric, so its rows are the columns of the column-major copy Eigen factors.
    const Eigen::Map<const Eigen::SparseMatrix<double, Eigen::RowMajor>> rows(
        A.rows, A.cols, A.outer[A.rows], A.outer, A.col, A.val);
    const CoarseMatrix coarse = rows;
    coarsest_ = std::make_unique<Eigen::SimplicialLLT<CoarseMatrix>>(coarse);
    if (coarsest_->info() != Eigen::Success) {
        throw Error(fmt::format("PCG(smoothedAggregation): the coarsest matrix ({} unknowns, level "
                                "{}) is not positive definite",
                                A.rows, levelCount_ - 1));
    }
    coarseRhs_.resize(A.rows);
    coarseSolution_.resize(A.rows);
}

void SmoothedAggregationPreconditioner::apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    if (levelCount_ == 0 || !coarsest_) {
        throw Error("PCG(smoothedAggregation): apply before update (no hierarchy was built)");
    }
    if (r.size() != levels_[0].A.rows || z.size() != r.size()) {
        throw Error(fmt::format("PCG(smoothedAggregation): vectors of size {} and {} for a "
                                "hierarchy of {} unknowns",
                                r.size(), z.size(), levels_[0].A.rows));
    }
    cycle(0, r.data(), z.data());
}

void SmoothedAggregationPreconditioner::cycle(std::size_t l, const double* b, double* x) const {
    const Level& level = levels_[l];
    const CsrView& A = level.A;
    const auto n = static_cast<std::size_t>(A.rows);
    if (l + 1 == levelCount_) {
        for (std::size_t i = 0; i < n; ++i) {
            coarseRhs_[static_cast<Eigen::Index>(i)] = b[i];
        }
        coarseSolution_ = coarsest_->solve(coarseRhs_);
        for (std::size_t i = 0; i < n; ++i) {
            x[i] = coarseSolution_[static_cast<Eigen::Index>(i)];
        }
        return;
    }
    if (l == 0) {
        // The finest level streams the single-precision copy of A (8 bytes an entry instead of
        // 12): a preconditioner need not be exact, and the copy of the symmetric A is symmetric.
        smoothAndCorrect(level, fineView(A), l, b, x);
    } else {
        smoothAndCorrect(level, A, l, b, x);
    }
}

template <class Value>
void SmoothedAggregationPreconditioner::smoothAndCorrect(const Level& level,
                                                         const BasicCsrView<Value>& A,
                                                         std::size_t l, const double* b,
                                                         double* x) const {
    double* r = level.r.data();
    level.smoother.smooth(A, level.invDiagonal, b, x, true, true, r, level.d.data(),
                          level.next.data());
    const Level& coarse = levels_[l + 1];
    multiply(level.R.view(), r, coarse.b.data());
    cycle(l + 1, coarse.b.data(), coarse.x.data());
    multiplyAdd(level.P.view(), coarse.x.data(), x); // x += P x_c
    level.smoother.smooth(A, level.invDiagonal, b, x, false, false, r, level.d.data(),
                          level.next.data());
}

double SmoothedAggregationPreconditioner::operatorComplexity() const {
    if (levelCount_ == 0) {
        return 0.0;
    }
    double total = 0.0;
    for (std::size_t l = 0; l < levelCount_; ++l) {
        total += levels_[l].A.outer[levels_[l].A.rows];
    }
    return total / levels_[0].A.outer[levels_[0].A.rows];
}

int SmoothedAggregationPreconditioner::unknowns(int level) const {
    return levels_.at(static_cast<std::size_t>(level)).A.rows;
}

namespace {

RegisterModel<Preconditioner::Registry> registerSmoothedAggregation{
    {"smoothedAggregation",
     {},
     "smoothed-aggregation algebraic multigrid, one V-cycle per apply (Chebyshev smoothing; "
     "parallel on the solver's threads)",
     [](const Dictionary& coeffs) -> std::unique_ptr<Preconditioner> {
         return std::make_unique<SmoothedAggregationPreconditioner>(
             SmoothedAggregationPreconditioner::Settings::read(coeffs));
     }}};

} // namespace

} // namespace mps
