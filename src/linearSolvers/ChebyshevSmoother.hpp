#pragma once

#include "linearSolvers/CsrMatrix.hpp"

#include <vector>

namespace mps {

//- An estimate of the largest eigenvalue of D^-1 A (A symmetric positive definite, D its
//  diagonal, given as invDiagonal): the largest Ritz value of `steps` Lanczos steps from a fixed
//  start vector, so the same bits for any thread count. A lower bound: callers widen it. work is
//  scratch (resized to 4 A.rows values).
//- The steps the multigrid takes for its bounds: the estimate is 5-8% low after six on the MPS
//  matrices (tested), which the callers' margins cover.
inline constexpr int lanczosBoundSteps = 6;

template <class Value>
double largestEigenvalueOfJacobi(const BasicCsrView<Value>& A,
                                 const std::vector<double>& invDiagonal, int steps,
                                 std::vector<double>& work);

//- Chebyshev polynomial smoothing of A x = b with the Jacobi-scaled operator D^-1 A on the
//  interval [upper / ratio, upper] (Adams, Brezina, Hu & Tuminaro 2003, "Parallel multigrid
//  smoothing: polynomial versus Gauss-Seidel", J. Comput. Phys. 188; the three-term recurrence
//  of Saad 2003, Algorithm 12.1). The error after it is q(D^-1 A) e with q the Chebyshev
//  polynomial of `degree`, normalised to q(0) = 1: a polynomial in D^-1 A, A-self-adjoint, so
//  the same smoother before and after the coarse correction keeps a V-cycle symmetric. Every loop
//  is row-wise and parallel.
struct ChebyshevSmoother {
    double upper = 0.0; // bound of the spectrum of D^-1 A
    double ratio = 4.0; // the interval is [upper / ratio, upper] (> 1)
    int degree = 2;

    //- Smooth x in place; xIsZero: start from x = 0 instead (whatever x holds), which saves one
    //  product; residualOut: leave b - A x in r (one product more, fused with the last update).
    //  r, d and next are work arrays of A.rows values; b, x, r, d and next must not alias.
    template <class Value>
    void smooth(const BasicCsrView<Value>& A, const std::vector<double>& invDiagonal,
                const double* b, double* x, bool xIsZero, bool residualOut, double* r, double* d,
                double* next) const;
};

} // namespace mps
