#include "linearSolvers/ChebyshevSmoother.hpp"

#include "core/Parallel.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

namespace mps {

namespace {

// A start vector with components of both signs and no lattice structure (a hash of the index),
// so it is not orthogonal to the top eigenvector of any regular stencil.
double startComponent(std::size_t i) {
    std::uint64_t h = (static_cast<std::uint64_t>(i) + 1) * 0x9E3779B97F4A7C15ULL;
    h ^= h >> 31;
    h *= 0xBF58476D1CE4E5B9ULL;
    h ^= h >> 29;
    return static_cast<double>(h >> 11) * 0x1.0p-53 - 0.5;
}

} // namespace

template <class Value>
double largestEigenvalueOfJacobi(const BasicCsrView<Value>& A,
                                 const std::vector<double>& invDiagonal, int steps,
                                 std::vector<double>& work) {
    // Lanczos on the symmetric B = D^-1/2 A D^-1/2, which has the eigenvalues of D^-1 A (Saad
    // 2003, Algorithm 6.15); the largest Ritz value of the tridiagonal T_k is the estimate.
    const auto n = static_cast<std::size_t>(A.rows);
    work.resize(4 * n);
    double* previous = work.data();
    double* q = work.data() + n;
    double* w = work.data() + 2 * n;
    double* scale = work.data() + 3 * n; // D^-1/2
    parallelFor(n, [&](std::size_t i) {
        scale[i] = std::sqrt(invDiagonal[i]);
        previous[i] = 0.0;
        q[i] = startComponent(i);
    });
    const double start = std::sqrt(deterministicSum(n, [&](std::size_t i) { return q[i] * q[i]; }));
    parallelFor(n, [&](std::size_t i) { q[i] /= start; });
    std::vector<double> alpha;
    std::vector<double> beta;
    double betaPrevious = 0.0;
    for (int k = 0; k < steps; ++k) {
        parallelFor(n, [&](std::size_t i) { w[i] = scale[i] * q[i]; });
        parallelFor(n, [&](std::size_t i) {
            double s = 0.0;
            for (int p = A.outer[i]; p < A.outer[i + 1]; ++p) {
                s += A.val[p] * w[A.col[p]];
            }
            previous[i] = scale[i] * s - betaPrevious * previous[i]; // B q_k - beta q_k-1
        });
        std::swap(previous, w); // w = B q_k - beta q_k-1; previous is free until q_k-1 is set
        const double a = deterministicSum(n, [&](std::size_t i) { return w[i] * q[i]; });
        alpha.push_back(a);
        parallelFor(n, [&](std::size_t i) { w[i] -= a * q[i]; });
        const double b = std::sqrt(deterministicSum(n, [&](std::size_t i) { return w[i] * w[i]; }));
        if (k + 1 == steps || !(b > 1e-12 * std::abs(a))) {
            break; // done, or an invariant subspace: T's eigenvalues are exact ones
        }
        beta.push_back(b);
        parallelFor(n, [&](std::size_t i) {
            previous[i] = q[i];
            q[i] = w[i] / b;
        });
        betaPrevious = b;
    }
    const auto k = static_cast<Eigen::Index>(alpha.size());
    if (k == 1) {
        return alpha[0];
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> tridiagonal;
    tridiagonal.computeFromTridiagonal(Eigen::Map<const Eigen::VectorXd>(alpha.data(), k),
                                       Eigen::Map<const Eigen::VectorXd>(beta.data(), k - 1),
                                       Eigen::EigenvaluesOnly);
    return tridiagonal.eigenvalues().maxCoeff();
}

template <class Value>
void ChebyshevSmoother::smooth(const BasicCsrView<Value>& A, const std::vector<double>& invDiagonal,
                               const double* b, double* x, bool xIsZero, bool residualOut,
                               double* r, double* d, double* next) const {
    const auto n = static_cast<std::size_t>(A.rows);
    const double lower = upper / ratio;
    const double theta = 0.5 * (upper + lower); // centre of the interval
    const double delta = 0.5 * (upper - lower); // half its width
    const double sigma = theta / delta;
    double rho = 1.0 / sigma;
    if (xIsZero) {
        parallelFor(n, [&](std::size_t i) {
            r[i] = b[i];
            d[i] = invDiagonal[i] * b[i] / theta;
        });
    } else {
        parallelFor(n, [&](std::size_t i) {
            double s = b[i];
            for (int p = A.outer[i]; p < A.outer[i + 1]; ++p) {
                s -= A.val[p] * x[A.col[p]];
            }
            r[i] = s;
            d[i] = invDiagonal[i] * s / theta;
        });
    }
    // Step k: x += d and r -= A d in one pass with the next direction (Saad 2003, Algorithm
    // 12.1), written to `next` because the product still reads d; with x = 0 the first step
    // sets x = d.
    for (int k = 0; k < degree; ++k) {
        const bool first = k == 0 && xIsZero;
        if (k == degree - 1 && !residualOut) {
            parallelFor(n, [&](std::size_t i) { x[i] = first ? d[i] : x[i] + d[i]; });
            break;
        }
        const bool last = k == degree - 1;
        const double rhoNext = 1.0 / (2.0 * sigma - rho);
        const double keep = rhoNext * rho;
        const double step = 2.0 * rhoNext / delta;
        parallelFor(n, [&](std::size_t i) {
            double s = 0.0;
            for (int p = A.outer[i]; p < A.outer[i + 1]; ++p) {
                s += A.val[p] * d[A.col[p]];
            }
            r[i] -= s;
            x[i] = first ? d[i] : x[i] + d[i];
            if (!last) {
                next[i] = keep * d[i] + step * invDiagonal[i] * r[i];
            }
        });
        std::swap(d, next);
        rho = rhoNext;
    }
}

template double largestEigenvalueOfJacobi(const BasicCsrView<double>&, const std::vector<double>&,
                                          int, std::vector<double>&);
template double largestEigenvalueOfJacobi(const BasicCsrView<float>&, const std::vector<double>&,
                                          int, std::vector<double>&);
template void ChebyshevSmoother::smooth(const BasicCsrView<double>&, const std::vector<double>&,
                                        const double*, double*, bool, bool, double*, double*,
                                        double*) const;
template void ChebyshevSmoother::smooth(const BasicCsrView<float>&, const std::vector<double>&,
                                        const double*, double*, bool, bool, double*, double*,
                                        double*) const;

} // namespace mps
