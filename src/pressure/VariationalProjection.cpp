#include "pressure/VariationalProjection.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "neighbourSearch/PairDisplacement.hpp"

#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace mps {

namespace {

//- sum_j |w'(r_j)| r_j over the lattice points j != 0 within re (spacing l0).
template <int Dim>
double latticeSlopeMoment(const Kernel& kernel, double re, double l0,
                          double (*slope)(const Kernel&, double, double)) {
    const int m = static_cast<int>(std::ceil(re / l0));
    double sum = 0.0;
    const int mz = Dim == 3 ? m : 0;
    for (int a = -m; a <= m; ++a) {
        for (int b = -m; b <= m; ++b) {
            for (int e = -mz; e <= mz; ++e) {
                const double r = l0 * std::sqrt(double(a * a + b * b + e * e));
                if (r > 0.0 && r < re) {
                    sum += -slope(kernel, r, re) * r;
                }
            }
        }
    }
    return sum;
}

} // namespace

template <int Dim>
double VariationalProjection<Dim>::slope(const Kernel& kernel, double r, double re) {
    if (!(r > 0.0) || r >= re) {
        return 0.0;
    }
    const double h = 1e-6 * re;
    const double a = std::max(r - h, 0.5 * r);
    const double b = std::min(r + h, re);
    return (kernel.weight(b, re) - kernel.weight(a, re)) / (b - a);
}

template <int Dim>
VariationalProjection<Dim>::VariationalProjection(const Kernel& kernel, double re, double l0,
                                                  double n0, double rho, double regularisation)
    : kernel_(kernel), re_(re), n0_(n0), rho_(rho), mu_(regularisation) {
    const double moment = latticeSlopeMoment<Dim>(kernel, re, l0, &slope);
    if (!(moment > 0.0) || !(n0 > 0.0) || !(rho > 0.0) || !(regularisation > 0.0)) {
        throw Error(fmt::format("variational projection: kernel slope moment {}, n0 {}, rho {} "
                                "and regularisation {} must be positive",
                                moment, n0, rho, regularisation));
    }
    c_ = Dim * n0 / moment; // exact gradient of a linear field on the lattice
}

template <int Dim>
Vector<Dim> VariationalProjection<Dim>::pairSlope(const Vector<Dim>& xfMinusXi, double r) const {
    return (slope(kernel_, r, re_) / r) * xfMinusXi;
}

template <int Dim>
void VariationalProjection<Dim>::gradient(std::span<const Vector<Dim>> x, const NeighbourList& list,
                                          std::span<const double> p,
                                          std::span<const ParticleKind> kinds,
                                          std::span<Vector<Dim>> grad) const {
    const double factor = c_ / n0_;
    withPairDisplacement<Dim>(list, [&](const auto& delta) {
        parallelFor(list.size(), [&](std::size_t f) { // each f writes grad[f] only
            Vector<Dim> sum = Vector<Dim>::Zero();
            if (kinds[f] == ParticleKind::fluid) {
                forPairs(list, f, [&](std::size_t j, double r) {
                    const double pj = kinds[j] == ParticleKind::dummy ? 0.0 : p[j];
                    // p_j dn_j/dx_f + p_f (the pair's part of dn_f/dx_f)
                    sum += (pj + p[f]) * pairSlope(delta(x[j], x[f]), r);
                });
            }
            grad[f] = factor * sum;
        });
    });
}

template <int Dim>
void VariationalProjection<Dim>::assemble(std::span<const Vector<Dim>> x, const NeighbourList& list,
                                          std::span<const ParticleKind> kinds,
                                          std::span<const Index> unknownOf,
                                          const SparseMatrix& laplacian, SparseMatrix& A,
                                          Eigen::VectorXd& b) {
    const Index m = laplacian.rows();
    const double unitWeight = 1.0 / (1.0 + mu_); // smooth modes, where J J^T ~ A_lap: weight 1
    const double coefficient = unitWeight * c_ / (rho_ * n0_ * n0_);
    // J over the unknowns (rows) and the fluid particles' coordinates (columns, Dim per fluid
    // particle), built column by column with sorted rows; J J^T is then Eigen's sparse product,
    // which accumulates each column of the result densely (no triplet list to sort).
    std::size_t fluid = 0;
    for (std::size_t f = 0; f < list.size(); ++f) {
        fluid += kinds[f] == ParticleKind::fluid;
    }
    jacobian_.resize(m, static_cast<Index>(Dim * fluid));
    starts_.assign(1, 0);
    rows_.clear();
    values_.clear();
    withPairDisplacement<Dim>(list, [&](const auto& delta) {
        for (std::size_t f = 0; f < list.size(); ++f) {
            if (kinds[f] != ParticleKind::fluid) {
                continue;
            }
            // Column f of J: dn_i/dx_f of each unknown neighbour i, and dn_f/dx_f.
            column_.clear();
            Vector<Dim> self = Vector<Dim>::Zero();
            forPairs(list, f, [&](std::size_t j, double r) {
                const Vector<Dim> s = pairSlope(delta(x[j], x[f]), r);
                self += s;
                if (unknownOf[j] >= 0) {
                    column_.emplace_back(unknownOf[j], s);
                }
            });
            if (unknownOf[f] >= 0) {
                column_.emplace_back(unknownOf[f], self);
            }
            std::sort(column_.begin(), column_.end(),
                      [](const auto& a, const auto& b) { return a.first < b.first; });
            for (int d = 0; d < Dim; ++d) {
                for (const auto& [i, s] : column_) {
                    rows_.push_back(i);
                    values_.push_back(s[d]);
                }
                starts_.push_back(static_cast<Index>(rows_.size()));
            }
        }
    });
    jacobian_.resizeNonZeros(static_cast<Index>(rows_.size()));
    std::copy(starts_.begin(), starts_.end(), jacobian_.outerIndexPtr());
    std::copy(rows_.begin(), rows_.end(), jacobian_.innerIndexPtr());
    std::copy(values_.begin(), values_.end(), jacobian_.valuePtr());
    product_ = jacobian_ * jacobian_.transpose();
    A = coefficient * product_ + (unitWeight * mu_) * laplacian;
    double scale = 0.0;
    for (Index k = 0; k < m; ++k) {
        scale = std::max(scale, A.coeff(k, k));
    }
    for (Index k = 0; k < m; ++k) {
        if (A.coeff(k, k) == 0.0) {
            A.coeffRef(k, k) = scale > 0.0 ? scale : 1.0; // reached by neither term: p = 0
            b[k] = 0.0;
        }
    }
    A.makeCompressed();
}

template class VariationalProjection<2>;
template class VariationalProjection<3>;

} // namespace mps
