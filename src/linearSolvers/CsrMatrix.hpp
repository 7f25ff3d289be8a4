#pragma once

#include "core/Parallel.hpp"
#include "linearSolvers/SparseMatrix.hpp"

#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <new>
#include <span>
#include <type_traits>
#include <utility>
#include <vector>

namespace mps {

//- A read-only view of a matrix in compressed sparse rows (columns sorted in each row): the
//  operand of the multigrid kernels, pointing either into an Eigen row-major matrix (the
//  pressure matrix itself, not copied) or into a CsrMatrix of the hierarchy. Value float: the
//  single-precision copy of the finest level's values that the cycle streams (the column
//  indices are the matrix's own).
template <class Value>
struct BasicCsrView {
    const int* outer = nullptr; // rows + 1 offsets
    const int* col = nullptr;
    const Value* val = nullptr;
    int rows = 0;
    int cols = 0;

    static BasicCsrView of(const SparseMatrix& A) requires std::same_as<Value, double> {
        return {A.outerIndexPtr(), A.innerIndexPtr(), A.valuePtr(), static_cast<int>(A.rows()),
                static_cast<int>(A.cols())};
    }
};

using CsrView = BasicCsrView<double>;

//- An allocator whose resize leaves new elements uninitialised (default-initialised, not
//  value-initialised): the entry arrays of the hierarchy are written in full right after they are
//  resized, and zeroing them first was a serial pass over tens of megabytes in every setup (the
//  shared scratch products grow back from a coarse level's size to the finest one's).
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
    template <class U>
    struct rebind {
        using other = DefaultInitAllocator<U>;
    };
    using std::allocator<T>::allocator;
    template <class U>
    void construct(U* p) noexcept(std::is_nothrow_default_constructible_v<U>) {
        ::new (static_cast<void*>(p)) U;
    }
    template <class U, class... Args>
    void construct(U* p, Args&&... args) {
        std::allocator_traits<std::allocator<T>>::construct(static_cast<std::allocator<T>&>(*this),
                                                            p, std::forward<Args>(args)...);
    }
};

template <class T>
using UninitialisedVector = std::vector<T, DefaultInitAllocator<T>>;

//- A matrix of the multigrid hierarchy (prolongator, restriction, coarse operator) in compressed
//  rows, built row by row in parallel; its arrays keep their capacity from one setup to the
//  next.
struct CsrMatrix {
    std::vector<int> outer;
    UninitialisedVector<int> col;
    UninitialisedVector<double> val;
    int rows = 0;
    int cols = 0;

    CsrView view() const;
    int nonZeros() const { return rows == 0 ? 0 : outer[static_cast<std::size_t>(rows)]; }
    //- With outer[i + 1] holding row i's entry count (outer[0] = 0): the row offsets, and col
    //  and val sized for them (their growth slack kept).
    void allocateFromRowCounts();
};

//- C = X Y (Gustavson's row-by-row product with a dense accumulator per thread, one pass). Each
//  row of C is summed in the order of X's row and then Y's rows and its columns are sorted, so
//  the result is the same bits for any thread count.
struct ProductScratch;
void multiply(const CsrView& X, const CsrView& Y, CsrMatrix& C, ProductScratch& scratch);

//- The per-thread buffers of the product, kept by the caller so that their memory is reused from
//  one setup to the next (fresh arrays of this size cost their page faults every time).
struct ProductScratch {
    struct Thread {
        std::vector<int> mark; // the row that last saw each column
        std::vector<double> sum;
        UninitialisedVector<int> cols; // the thread's rows of C, one after the other
        UninitialisedVector<double> vals;
    };
    std::vector<Thread> threads;
};

//- T = X^T (a counting pass over X's columns; rows of T come out sorted).
void transpose(const CsrView& X, CsrMatrix& T);

//- Y = the rows of X that rowOf picks: row i of Y is row rowOf[i] of X, empty where
//  rowOf[i] < 0 (a prefix sum over the counts, then the rows copied in parallel).
void gatherRows(const CsrView& X, std::span<const std::int32_t> rowOf, CsrMatrix& Y);

//- Y = X with column c renamed newColumn[c] and dropped where that is < 0; Y has `columns`
//  columns. Rows stay sorted where newColumn is increasing on the kept columns.
void renumberColumns(const CsrView& X, std::span<const std::int32_t> newColumn, int columns,
                     CsrMatrix& Y);

//- y = X x on raw arrays (x of X.cols, y of X.rows), in parallel over rows.
template <class Value>
void multiply(const BasicCsrView<Value>& X, const double* x, double* y) {
    parallelFor(static_cast<std::size_t>(X.rows), [&](std::size_t i) {
        double s = 0.0;
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            s += X.val[p] * x[X.col[p]];
        }
        y[i] = s;
    });
}

//- y += X x, in parallel over rows.
inline void multiplyAdd(const CsrView& X, const double* x, double* y) {
    parallelFor(static_cast<std::size_t>(X.rows), [&](std::size_t i) {
        double s = 0.0;
        for (int p = X.outer[i]; p < X.outer[i + 1]; ++p) {
            s += X.val[p] * x[X.col[p]];
        }
        y[i] += s;
    });
}

//- X's diagonal (0 where a row has no diagonal entry), in parallel over rows.
void diagonalOf(const CsrView& X, std::vector<double>& diagonal);

} // namespace mps
