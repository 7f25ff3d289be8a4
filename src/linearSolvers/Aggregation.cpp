#include "linearSolvers/Aggregation.hpp"

#include "core/GrowingStorage.hpp"
#include "core/Parallel.hpp"
#include "linearSolvers/ChebyshevSmoother.hpp"

#include <cmath>
#include <cstddef>

namespace mps {

void Aggregation::build(const CsrView& A, const std::vector<double>& diagonal, double threshold,
                        CsrMatrix& filtered) {
    const auto n = static_cast<std::size_t>(A.rows);
    filtered.rows = A.rows;
    filtered.cols = A.cols;
    filtered.outer.assign(n + 1, 0);
    rootDiagonal_.resize(n);
    parallelFor(n, [&](std::size_t i) { rootDiagonal_[i] = std::sqrt(diagonal[i]); });
    resizeWithSlack(strong_, static_cast<std::size_t>(A.outer[A.rows]));
    parallelFor(n, [&](std::size_t i) {
        int count = 1; // the diagonal
        const double bound = threshold * rootDiagonal_[i];
        for (int p = A.outer[i]; p < A.outer[i + 1]; ++p) {
            const auto j = static_cast<std::size_t>(A.col[p]);
            const bool strong = j != i && std::abs(A.val[p]) >= bound * rootDiagonal_[j];
            strong_[static_cast<std::size_t>(p)] = strong ? 1 : 0;
            count += strong ? 1 : 0;
        }
        filtered.outer[i + 1] = count;
    });
    filtered.allocateFromRowCounts();
    parallelFor(n, [&](std::size_t i) {
        auto at = static_cast<std::size_t>(filtered.outer[i]);
        double lumped = 0.0; // the weak connections, added to the diagonal
        std::size_t diagonalAt = at;
        for (int p = A.outer[i]; p < A.outer[i + 1]; ++p) {
            const int j = A.col[p];
            if (j == static_cast<int>(i) || strong_[static_cast<std::size_t>(p)] != 0) {
                diagonalAt = j == static_cast<int>(i) ? at : diagonalAt;
                filtered.col[at] = j;
                filtered.val[at++] = A.val[p];
            } else {
                lumped += A.val[p];
            }
        }
        const double lumpedDiagonal = filtered.val[diagonalAt] + lumped;
        // Keep A_ii where lumping would not leave a positive diagonal (not an M-matrix row).
        if (lumpedDiagonal > 0.0) {
            filtered.val[diagonalAt] = lumpedDiagonal;
        }
    });

    // The three passes over the strong graph (the off-diagonal pattern of A_F), in row order.
    constexpr int free = -1;
    aggregateOf.assign(n, free);
    aggregates = 0;
    const auto strongOf = [&](std::size_t i, auto&& visit) {
        for (int p = filtered.outer[i]; p < filtered.outer[i + 1]; ++p) {
            const int j = filtered.col[static_cast<std::size_t>(p)];
            if (j != static_cast<int>(i)) {
                visit(static_cast<std::size_t>(j), p);
            }
        }
    };
    for (std::size_t i = 0; i < n; ++i) {
        if (aggregateOf[i] != free) {
            continue;
        }
        bool allFree = true;
        bool any = false;
        strongOf(i, [&](std::size_t j, int) {
            any = true;
            allFree = allFree && aggregateOf[j] == free;
        });
        if (any && allFree) {
            aggregateOf[i] = aggregates;
            strongOf(i, [&](std::size_t j, int) { aggregateOf[j] = aggregates; });
            ++aggregates;
        }
    }
    // Pass 2 joins first-pass aggregates only: decide from a snapshot, then commit.
    std::vector<int> joins(n, free);
    for (std::size_t i = 0; i < n; ++i) {
        if (aggregateOf[i] != free) {
            continue;
        }
        double strongest = 0.0;
        strongOf(i, [&](std::size_t j, int p) {
            const double a = std::abs(filtered.val[static_cast<std::size_t>(p)]);
            if (aggregateOf[j] != free && a > strongest) {
                strongest = a;
                joins[i] = aggregateOf[j];
            }
        });
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (joins[i] != free) {
            aggregateOf[i] = joins[i];
        }
    }
    for (std::size_t i = 0; i < n; ++i) {
        if (aggregateOf[i] != free) {
            continue;
        }
        aggregateOf[i] = aggregates;
        strongOf(i, [&](std::size_t j, int) {
            if (aggregateOf[j] == free) {
                aggregateOf[j] = aggregates;
            }
        });
        ++aggregates;
    }
}

void Aggregation::prolongator(CsrMatrix& filtered, CsrMatrix& tentative, CsrMatrix& P,
                              std::vector<double>& work, ProductScratch& scratch) const {
    const auto n = static_cast<std::size_t>(filtered.rows);
    std::vector<double> invDiagonal;
    diagonalOf(filtered.view(), invDiagonal); // positive: build() keeps A_F's diagonal so
    parallelFor(n, [&](std::size_t i) { invDiagonal[i] = 1.0 / invDiagonal[i]; });
    const double lambda =
        largestEigenvalueOfJacobi(filtered.view(), invDiagonal, lanczosBoundSteps, work);
    const double omega = 4.0 / (3.0 * lambda); // Vanek, Mandel & Brezina 1996, eq (3.4)

    // A_F becomes the smoother S = I - omega D_F^-1 A_F, in place.
    parallelFor(n, [&](std::size_t i) {
        for (int p = filtered.outer[i]; p < filtered.outer[i + 1]; ++p) {
            const auto at = static_cast<std::size_t>(p);
            const double s = -omega * invDiagonal[i] * filtered.val[at];
            filtered.val[at] = filtered.col[at] == static_cast<int>(i) ? 1.0 + s : s;
        }
    });

    tentative.rows = filtered.rows;
    tentative.cols = aggregates;
    tentative.outer.resize(n + 1);
    tentative.col.resize(n);
    tentative.val.assign(n, 1.0);
    for (std::size_t i = 0; i <= n; ++i) {
        tentative.outer[i] = static_cast<int>(i);
    }
    for (std::size_t i = 0; i < n; ++i) {
        tentative.col[i] = aggregateOf[i];
    }
    multiply(filtered.view(), tentative.view(), P, scratch);
}

} // namespace mps
