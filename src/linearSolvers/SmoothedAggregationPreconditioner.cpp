#include "linearSolvers/SmoothedAggregationPreconditioner.hpp"

#include "core/Error.hpp"
#include "core/GrowingStorage.hpp"
#include "core/Parallel.hpp"
#include "linearSolvers/SparseOps.hpp"

#include <algorithm>
#include <fmt/core.h>
#include <utility>

namespace mps {

namespace {

// The widening of the Lanczos estimate for the Chebyshev bound (a lower bound of the largest
// eigenvalue, 5-8% low after lanczosBoundSteps steps on the MPS matrices) to an upper one.
constexpr double boundMargin = 1.1;
// A level that aggregates fewer rows than this into each coarse unknown ends the hierarchy: its
// coarse level would cost about as much as itself.
constexpr double stalledCoarsening = 0.9;
// A kept setup is rebuilt when more than 1 in this many of its unknowns came or went.
constexpr std::size_t maxChangedFraction = 50;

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
    s.setupInterval = coeffs.getIntOrDefault("setupInterval", s.setupInterval, Range::atLeast(1));
    return s;
}

SmoothedAggregationPreconditioner::SmoothedAggregationPreconditioner(const Settings& settings)
    : settings_(settings) {}

SmoothedAggregationPreconditioner::~SmoothedAggregationPreconditioner() = default;

void SmoothedAggregationPreconditioner::identify(const UnknownIdentity& identity) {
    pending_ = identity;
    pendingSet_ = true;
}

void SmoothedAggregationPreconditioner::update(const SparseMatrix& A) {
    const bool identified = std::exchange(pendingSet_, false);
    const bool keep = settings_.setupInterval > 1 && identified;
    if (keep && solvesOnSetup_ > 0 && solvesOnSetup_ < settings_.setupInterval) {
        const int solves = std::exchange(solvesOnSetup_, 0); // 0 until the refresh is complete
        if (refreshFinest(A)) {
            solvesOnSetup_ = solves + 1;
            return;
        }
    }
    solvesOnSetup_ = 0;
    refreshed_ = false;
    setup(A);
    ++setups_;
    if (keep && rememberSetup(A)) {
        solvesOnSetup_ = 1;
    }
}

void SmoothedAggregationPreconditioner::solved(int iterations) {
    if (solvesOnSetup_ == 1) {
        setupIterations_ = iterations;
    } else if (solvesOnSetup_ > 1 && iterations > 2 * setupIterations_ + 2) {
        solvesOnSetup_ = 0; // the matrix has moved too far from the setup's
    }
}

bool SmoothedAggregationPreconditioner::rememberSetup(const SparseMatrix& A) {
    const auto m = static_cast<std::size_t>(A.rows());
    if (levelCount_ < 2 || pending_.particleOf.size() != m) {
        return false; // one exact level (nothing to keep), or not this matrix's identity
    }
    setupUnknownOf_.assign(pending_.particles, -1);
    for (std::size_t k = 0; k < m; ++k) {
        const Index i = pending_.particleOf[k];
        if (i < 0 || static_cast<std::size_t>(i) >= pending_.particles ||
            setupUnknownOf_[static_cast<std::size_t>(i)] >= 0) {
            return false; // not one particle per unknown
        }
        setupUnknownOf_[static_cast<std::size_t>(i)] = static_cast<Index>(k);
    }
    setupLayout_ = pending_.layout;
    return true;
}

bool SmoothedAggregationPreconditioner::refreshFinest(const SparseMatrix& A) {
    const auto m = static_cast<std::size_t>(A.rows());
    if (pending_.layout != setupLayout_ || pending_.particles != setupUnknownOf_.size() ||
        pending_.particleOf.size() != m) {
        return false;
    }
    const Level& fine = levels_[0];
    const auto setupRows = static_cast<std::size_t>(fine.P.rows);
    setupIndexOf_.resize(m);
    currentIndexOf_.assign(setupRows, -1);
    // Particle order numbers both the setup's unknowns and A's, so the map is increasing.
    parallelFor(m, [&](std::size_t k) {
        const auto i = static_cast<std::size_t>(pending_.particleOf[k]);
        const Index j = i < setupUnknownOf_.size() ? setupUnknownOf_[i] : -1;
        setupIndexOf_[k] = j;
        if (j >= 0) {
            currentIndexOf_[static_cast<std::size_t>(j)] = static_cast<Index>(k);
        }
    });
    const auto kept = static_cast<std::size_t>(std::count_if(
        currentIndexOf_.begin(), currentIndexOf_.end(), [](Index k) { return k >= 0; }));
    const auto mapped = static_cast<std::size_t>(
        std::count_if(setupIndexOf_.begin(), setupIndexOf_.end(), [](Index j) { return j >= 0; }));
    if (mapped != kept) {
        return false; // two unknowns of one particle: not an identity to map by
    }
    // Particles that joined or left the unknowns (the free surface moves) since the setup: a few
    // near the surface; many would leave the kept aggregates a poor coarse space.
    if (((m - kept) + (setupRows - kept)) * maxChangedFraction > setupRows) {
        return false;
    }
    takeFinest(A);
    gatherRows(fine.P.view(), setupIndexOf_, refreshedP_);
    renumberColumns(fine.R.view(), currentIndexOf_, static_cast<int>(m), refreshedR_);
    refreshed_ = true;
    return true;
}

void SmoothedAggregationPreconditioner::takeFinest(const SparseMatrix& A) {
    sparseOps::diagonalPositions(A, diagonalPositions_, "PCG(smoothedAggregation)");
    Level& level = levels_[0];
    level.A = CsrView::of(A);
    const CsrView& M = level.A;
    const auto n = static_cast<std::size_t>(M.rows);
    level.diagonal.resize(n);
    level.invDiagonal.resize(n);
    parallelFor(n, [&](std::size_t i) { // the positions diagonalPositions found (and checked)
        level.diagonal[i] = M.val[diagonalPositions_[static_cast<Eigen::Index>(i)]];
        level.invDiagonal[i] = 1.0 / level.diagonal[i];
    });
    resizeWithSlack(fineValues_, static_cast<std::size_t>(M.outer[M.rows]));
    parallelFor(n, [&](std::size_t i) {
        for (int p = M.outer[i]; p < M.outer[i + 1]; ++p) {
            fineValues_[static_cast<std::size_t>(p)] = static_cast<float>(M.val[p]);
        }
    });
    for (auto* v : {&level.x, &level.r, &level.d, &level.next}) {
        v->resize(n);
    }
}

void SmoothedAggregationPreconditioner::setup(const SparseMatrix& A) {
    levelCount_ = 0;
    coarsest_.reset();
    for (std::size_t l = 0;; ++l) {
        if (levels_.size() <= l) {
            levels_.emplace_back();
        }
        Level& level = levels_[l];
        if (l == 0) {
            takeFinest(A);
        } else {
            level.A = level.owned.view();
            diagonalOf(level.A, level.diagonal);
            level.invDiagonal.resize(level.diagonal.size());
            for (std::size_t i = 0; i < level.diagonal.size(); ++i) {
                if (!(level.diagonal[i] > 0.0)) {
                    throw Error(fmt::format("PCG(smoothedAggregation): the coarse matrix of level "
                                            "{} has a non-positive diagonal at row {} ({}): the "
                                            "pressure matrix is not positive definite",
                                            l, i, level.diagonal[i]));
                }
                level.invDiagonal[i] = 1.0 / level.diagonal[i];
            }
            for (auto* v : {&level.b, &level.x, &level.r, &level.d, &level.next}) {
                v->resize(level.diagonal.size());
            }
        }
        const CsrView& M = level.A;
        const auto n = static_cast<std::size_t>(M.rows);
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
    // A refreshed finest level maps its unknowns to the kept aggregates by particle: P = S^T P_s
    // and R = P^T, S the injection into the setup's unknowns. The V-cycle stays symmetric, and
    // positive definite while the smoother converges on the new A: the smoother's bound keeps a
    // margin over the setup's spectrum, which moves little in setupInterval steps.
    const bool refreshed = l == 0 && refreshed_;
    const CsrMatrix& P = refreshed ? refreshedP_ : level.P;
    const CsrMatrix& R = refreshed ? refreshedR_ : level.R;
    const Level& coarse = levels_[l + 1];
    multiply(R.view(), r, coarse.b.data());
    cycle(l + 1, coarse.b.data(), coarse.x.data());
    multiplyAdd(P.view(), coarse.x.data(), x); // x += P x_c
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
