#include "linearSolvers/CsrMatrix.hpp"

#include "core/Parallel.hpp"

#include <algorithm>
#include <cstddef>

namespace mps {

CsrView CsrMatrix::view() const {
    return {outer.data(), col.data(), val.data(), rows, cols};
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
        std::vector<int>& mark = own.mark;
        std::vector<double>& sum = own.sum;
        std::vector<int>& cols = own.cols;
        std::vector<double>& vals = own.vals;
        mark.assign(static_cast<std::size_t>(Y.cols), -1);
        sum.resize(static_cast<std::size_t>(Y.cols));
        cols.clear();
        vals.clear();
        for (int i = begin; i < end; ++i) {
            const std::size_t first = cols.size();
            for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
                const int k = X.col[p];
                const double a = X.val[p];
                for (int q = Y.outer[k]; q < Y.outer[k + 1]; ++q) {
                    const auto c = static_cast<std::size_t>(Y.col[q]);
                    if (mark[c] != i) {
                        mark[c] = i;
                        sum[c] = a * Y.val[q];
                        cols.push_back(Y.col[q]);
                    } else {
                        sum[c] += a * Y.val[q];
                    }
                }
            }
            std::sort(cols.begin() + static_cast<std::ptrdiff_t>(first), cols.end());
            for (std::size_t k = first; k < cols.size(); ++k) {
                vals.push_back(sum[static_cast<std::size_t>(cols[k])]);
            }
            C.outer[static_cast<std::size_t>(i) + 1] = static_cast<int>(cols.size() - first);
        }
#pragma omp barrier
#pragma omp single
        {
            for (int i = 0; i < rows; ++i) {
                C.outer[static_cast<std::size_t>(i) + 1] += C.outer[static_cast<std::size_t>(i)];
            }
            const auto nonZeros = static_cast<std::size_t>(C.outer[static_cast<std::size_t>(rows)]);
            C.col.resize(nonZeros);
            C.val.resize(nonZeros);
        }
        const auto offset = static_cast<std::ptrdiff_t>(C.outer[static_cast<std::size_t>(begin)]);
        std::copy(cols.begin(), cols.end(), C.col.begin() + offset);
        std::copy(vals.begin(), vals.end(), C.val.begin() + offset);
    }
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
    T.col.resize(static_cast<std::size_t>(nonZeros));
    T.val.resize(static_cast<std::size_t>(nonZeros));
    std::vector<int> next(T.outer.begin(), T.outer.end() - 1);
    for (int i = 0; i < X.rows; ++i) {
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            const auto at = static_cast<std::size_t>(next[static_cast<std::size_t>(X.col[p])]++);
            T.col[at] = i;
            T.val[at] = X.val[p];
        }
    }
}

} // namespace mps
