#include "linearSolvers/CsrMatrix.hpp"

#include "core/GrowingStorage.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <cstddef>

namespace mps {

CsrView CsrMatrix::view() const {
    return {outer.data(), col.data(), val.data(), rows, cols};
}

void CsrMatrix::allocateFromRowCounts() {
    const auto n = static_cast<std::size_t>(rows);
    for (std::size_t i = 0; i < n; ++i) {
        outer[i + 1] += outer[i];
    }
    resizeWithSlack(col, static_cast<std::size_t>(outer[n]));
    resizeWithSlack(val, static_cast<std::size_t>(outer[n]));
}

void multiply(const CsrView& X, const CsrView& Y, CsrMatrix& C, ProductScratch& scratch) {
    const int rows = X.rows;
    scratch.threads.resize(static_cast<std::size_t>(threadCount()));
    C.rows = rows;
    C.cols = Y.cols;
    C.outer.assign(static_cast<std::size_t>(rows) + 1, 0);
    const bool parallel = static_cast<std::size_t>(rows) >= parallelThreshold;
    // One pass: each thread computes a contiguous block of rows into its own buffers (its rows'
    // lengths straight into C.outer), then, once the offsets are known, copies them into place.
#pragma omp parallel if (parallel)
    {
        const int team = teamSize();
        const int t = threadIndex();
        const int begin = static_cast<int>(static_cast<long long>(rows) * t / team);
        const int end = static_cast<int>(static_cast<long long>(rows) * (t + 1) / team);
        ProductScratch::Thread& own = scratch.threads[static_cast<std::size_t>(t)];
        own.mark.assign(static_cast<std::size_t>(Y.cols), -1);
        own.sum.resize(static_cast<std::size_t>(Y.cols));
        own.cols.clear();
        own.vals.clear();
        // Local copies of every pointer: the stores below could alias the views' members, and
        // reloading them in the inner loop cost a third of its time.
        int* const mark = own.mark.data();
        double* const sum = own.sum.data();
        const int* const xOuter = X.outer;
        const int* const xCol = X.col;
        const double* const xVal = X.val;
        const int* const yOuter = Y.outer;
        const int* const yCol = Y.col;
        const double* const yVal = Y.val;
        for (int i = begin; i < end; ++i) {
            int bound = 0; // the row's length if no two products shared a column
            for (int p = xOuter[i]; p < xOuter[i + 1]; ++p) {
                bound += yOuter[xCol[p] + 1] - yOuter[xCol[p]];
            }
            const std::size_t first = own.cols.size();
            own.cols.resize(first + static_cast<std::size_t>(bound)); // no zeroing (uninitialised)
            int* const row = own.cols.data() + first;
            int length = 0;
            for (int p = xOuter[i]; p < xOuter[i + 1]; ++p) {
                const int k = xCol[p];
                const double a = xVal[p];
                for (int q = yOuter[k]; q < yOuter[k + 1]; ++q) {
                    const int c = yCol[q];
                    const double v = a * yVal[q];
                    if (mark[c] != i) {
                        mark[c] = i;
                        sum[c] = v;
                        row[length++] = c;
                    } else {
                        sum[c] += v;
                    }
                }
            }
            own.cols.resize(first + static_cast<std::size_t>(length));
            std::sort(row, row + length);
            own.vals.resize(first + static_cast<std::size_t>(length));
            double* const values = own.vals.data() + first;
            for (int k = 0; k < length; ++k) {
                values[k] = sum[row[k]];
            }
            C.outer[static_cast<std::size_t>(i) + 1] = length;
        }
#pragma omp barrier
#pragma omp single
        {
            for (int i = 0; i < rows; ++i) {
                C.outer[static_cast<std::size_t>(i) + 1] += C.outer[static_cast<std::size_t>(i)];
            }
            const auto nonZeros = static_cast<std::size_t>(C.outer[static_cast<std::size_t>(rows)]);
            resizeWithSlack(C.col, nonZeros);
            resizeWithSlack(C.val, nonZeros);
        }
        const auto offset = static_cast<std::ptrdiff_t>(C.outer[static_cast<std::size_t>(begin)]);
        std::copy(own.cols.begin(), own.cols.end(), C.col.begin() + offset);
        std::copy(own.vals.begin(), own.vals.end(), C.val.begin() + offset);
    }
}

void diagonalOf(const CsrView& X, std::vector<double>& diagonal) {
    diagonal.resize(static_cast<std::size_t>(X.rows));
    parallelFor(diagonal.size(), [&](std::size_t i) {
        double a = 0.0;
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            if (X.col[p] == static_cast<int>(i)) {
                a = X.val[p];
            }
        }
        diagonal[i] = a;
    });
}

void transpose(const CsrView& X, CsrMatrix& T) {
    T.rows = X.cols;
    T.cols = X.rows;
    T.outer.assign(static_cast<std::size_t>(X.cols) + 1, 0);
    const int nonZeros = X.rows == 0 ? 0 : X.outer[X.rows];
    for (int p = 0; p < nonZeros; ++p) {
        ++T.outer[static_cast<std::size_t>(X.col[p]) + 1];
    }
    for (int c = 0; c < X.cols; ++c) {
        T.outer[static_cast<std::size_t>(c) + 1] += T.outer[static_cast<std::size_t>(c)];
    }
    resizeWithSlack(T.col, static_cast<std::size_t>(nonZeros));
    resizeWithSlack(T.val, static_cast<std::size_t>(nonZeros));
    std::vector<int> next(T.outer.begin(), T.outer.end() - 1);
    for (int i = 0; i < X.rows; ++i) {
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            const auto at = static_cast<std::size_t>(next[static_cast<std::size_t>(X.col[p])]++);
            T.col[at] = i;
            T.val[at] = X.val[p];
        }
    }
}

void gatherRows(const CsrView& X, std::span<const std::int32_t> rowOf, CsrMatrix& Y) {
    const std::size_t m = rowOf.size();
    Y.rows = static_cast<int>(m);
    Y.cols = X.cols;
    Y.outer.resize(m + 1);
    Y.outer[0] = 0;
    parallelFor(m, [&](std::size_t i) {
        const std::int32_t r = rowOf[i];
        Y.outer[i + 1] = r < 0 ? 0 : X.outer[r + 1] - X.outer[r];
    });
    Y.allocateFromRowCounts();
    parallelFor(m, [&](std::size_t i) {
        const std::int32_t r = rowOf[i];
        if (r >= 0) {
            std::copy(X.col + X.outer[r], X.col + X.outer[r + 1], Y.col.data() + Y.outer[i]);
            std::copy(X.val + X.outer[r], X.val + X.outer[r + 1], Y.val.data() + Y.outer[i]);
        }
    });
}

void renumberColumns(const CsrView& X, std::span<const std::int32_t> newColumn, int columns,
                     CsrMatrix& Y) {
    const auto rows = static_cast<std::size_t>(X.rows);
    Y.rows = X.rows;
    Y.cols = columns;
    Y.outer.resize(rows + 1);
    Y.outer[0] = 0;
    parallelFor(rows, [&](std::size_t i) {
        int kept = 0;
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            kept += newColumn[static_cast<std::size_t>(X.col[p])] >= 0 ? 1 : 0;
        }
        Y.outer[i + 1] = kept;
    });
    Y.allocateFromRowCounts();
    parallelFor(rows, [&](std::size_t i) {
        auto at = static_cast<std::size_t>(Y.outer[i]);
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            const std::int32_t c = newColumn[static_cast<std::size_t>(X.col[p])];
            if (c >= 0) {
                Y.col[at] = c;
                Y.val[at++] = X.val[p];
            }
        }
    });
}

} // namespace mps
