#include "shifting/ParticleShifting.hpp"

#include "core/Parallel.hpp"
#include "neighbourSearch/PairDisplacement.hpp"
#include "neighbourSearch/PairsWithin.hpp"

#include <algorithm>
#include <cmath>

namespace mps {

template <int Dim>
std::unique_ptr<ParticleShifting<Dim>>
ParticleShifting<Dim>::New(const Dictionary& schemes, const Discretisation<Dim>& discretisation) {
    const Dictionary coeffs = schemes.modelCoeffs("shifting");
    if (!schemes.found("shifting")) {
        return schemes.selectOrDefault<Registry>("shifting", "none")
            .factory(coeffs, discretisation);
    }
    const auto& entry = schemes.isDict("shifting") ? coeffs.select<Registry>("type")
                                                   : schemes.select<Registry>("shifting");
    return entry.factory(coeffs, discretisation);
}

template <int Dim>
ParticleShifting<Dim>::ParticleShifting(const Discretisation<Dim>& discretisation)
    : discretisation_(&discretisation) {}

template <int Dim>
ParticleShifting<Dim>::ParticleShifting(const Dictionary& coeffs,
                                        const Discretisation<Dim>& discretisation)
    : discretisation_(&discretisation), radius_(discretisation.numberDensity().re),
      maxShift_(coeffs.getOrDefault("maxShift", 0.1, Range{0.0, 0.5, true, true})),
      correctVelocity_(coeffs.getOrDefault("correctVelocity", true)) {}

template <int Dim>
typename ParticleShifting<Dim>::Report
ParticleShifting<Dim>::shift(ParticleSet<Dim>& set, const NeighbourList& list,
                             std::span<const std::uint8_t> surface, double dt) {
    const std::size_t n = set.size();
    dr_.assign(n, Vector<Dim>::Zero());
    displacements(set, list, dt, dr_);
    keepOnSurface(set, list, surface);
    const double l0 = discretisation_->spacing();
    const double cap = maxShift_ * l0;
    parallelFor(n, [&](std::size_t i) {
        const double length = dr_[i].norm();
        if (length > cap) {
            dr_[i] *= cap / length;
        }
    });
    if (correctVelocity_) {
        correctVelocities(set, list);
    }
    Report report;
    auto& x = set.positions();
    const auto& kinds = set.kinds();
    for (std::size_t i = 0; i < n; ++i) {
        if (kinds[i] != ParticleKind::fluid || dr_[i] == Vector<Dim>::Zero()) {
            continue;
        }
        x[i] += dr_[i];
        ++report.shifted;
        report.largestShift = std::max(report.largestShift, dr_[i].norm() / l0);
    }
    return report;
}

template <int Dim>
void ParticleShifting<Dim>::keepOnSurface(const ParticleSet<Dim>& set, const NeighbourList& list,
                                          std::span<const std::uint8_t> surface) {
    const auto& x = set.positions();
    const auto& kinds = set.kinds();
    const double re = radius_;
    // Below this the neighbours' pull has no direction: no normal, so no shift.
    const double noDirection = 1e-3 * discretisation_->numberDensity().n0;
    discretisation_->withKernel([&](const auto& kernel) {
        withPairDisplacement<Dim>(list, [&](const auto& delta) {
            parallelFor(set.size(), [&](std::size_t i) {
                if (kinds[i] != ParticleKind::fluid) {
                    return;
                }
                bool nearSurface = surface[i] != 0;
                Vector<Dim> pull = Vector<Dim>::Zero(); // toward the neighbours: minus the normal
                detail::forPairsWithin<Dim>(list, x, i, re, delta,
                                            [&](std::size_t j, double r, const Vector<Dim>& e) {
                                                nearSurface = nearSurface || surface[j] != 0;
                                                pull += kernel.weight(r, re) * e;
                                            });
                if (!nearSurface) {
                    return;
                }
                const double length = pull.norm();
                if (length < noDirection) {
                    dr_[i].setZero();
                    return;
                }
                const Vector<Dim> normal = -pull / length;
                dr_[i] -= dr_[i].dot(normal) * normal; // Lind et al. 2012: (I - n n) dr
            });
        });
    });
}

template <int Dim>
void ParticleShifting<Dim>::correctVelocities(ParticleSet<Dim>& set, const NeighbourList& list) {
    const auto& x = set.positions();
    auto& u = set.velocities();
    const auto& kinds = set.kinds();
    const double re = radius_;
    const double factor = Dim / discretisation_->numberDensity().n0;
    du_.assign(set.size(), Vector<Dim>::Zero());
    discretisation_->withKernel([&](const auto& kernel) {
        withPairDisplacement<Dim>(list, [&](const auto& delta) {
            parallelFor(set.size(), [&](std::size_t i) {
                if (kinds[i] != ParticleKind::fluid || dr_[i] == Vector<Dim>::Zero()) {
                    return;
                }
                Vector<Dim> sum = Vector<Dim>::Zero();
                detail::forPairsWithin<Dim>(
                    list, x, i, re, delta, [&](std::size_t j, double r, const Vector<Dim>& e) {
                        // eq (6) on each component, times dr: (u_j - u_i) (r_ij . dr) w / r^2
                        sum += (kernel.weight(r, re) * e.dot(dr_[i]) / r) * (u[j] - u[i]);
                    });
                du_[i] = factor * sum;
            });
        });
    });
    parallelFor(set.size(), [&](std::size_t i) { u[i] += du_[i]; });
}

template class ParticleShifting<2>;
template class ParticleShifting<3>;

} // namespace mps
