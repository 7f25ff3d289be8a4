#include "solver/BlowUpDetector.hpp"

#include <cmath>
#include <fmt/core.h>
#include <limits>

namespace mps {

namespace {
template <int Dim>
std::string at(const Vector<Dim>& x) {
    std::string s = "(";
    for (int d = 0; d < Dim; ++d) {
        s += fmt::format("{}{:.4g}", d ? ", " : "", x[d]);
    }
    return s + ")";
}

// The particle as the written times name it: its particleId, since the solver re-sorts the set
// every few steps and an index names nothing outside the step (its index without the field).
template <int Dim>
double particleName(const ParticleSet<Dim>& set, std::size_t i) {
    return set.hasScalarField(particleIdFieldName) ? set.scalarField(particleIdFieldName)[i]
                                                   : static_cast<double>(i);
}
} // namespace

template <int Dim>
BlowUpDetector<Dim>::BlowUpDetector(const ControlDict::BlowUp& settings,
                                    const ParticleSet<Dim>& initial, double g, double n0)
    : lower_(Vector<Dim>::Constant(std::numeric_limits<double>::infinity())),
      upper_(Vector<Dim>::Constant(-std::numeric_limits<double>::infinity())),
      maxDensity_(settings.maxNumberDensityRatio * n0) {
    double fluidLow = std::numeric_limits<double>::infinity();
    double fluidHigh = -fluidLow;
    double fastest = 0.0; // the fluid's largest initial speed (a flow started moving)
    for (std::size_t i = 0; i < initial.size(); ++i) {
        const auto& x = initial.positions()[i];
        lower_ = lower_.cwiseMin(x);
        upper_ = upper_.cwiseMax(x);
        if (initial.kinds()[i] == ParticleKind::fluid) {
            fluidLow = std::min(fluidLow, x[Dim - 1]);
            fluidHigh = std::max(fluidHigh, x[Dim - 1]);
            fastest = std::max(fastest, initial.velocities()[i].norm());
        }
    }
    const Vector<Dim> margin = settings.domainMargin * (upper_ - lower_);
    lower_ -= margin;
    upper_ += margin;
    const double height = std::max(fluidHigh - fluidLow, 0.0);
    // Ten times the free-fall speed over the fluid's height, or its fastest start without gravity.
    const double freeFall = std::sqrt(2.0 * g * std::max(height, 1e-3));
    maxVelocity_ =
        settings.maxVelocity ? *settings.maxVelocity : 10.0 * std::max(freeFall, fastest);
}

template <int Dim>
BlowUpDetector<Dim>::BlowUpDetector(const ControlDict::BlowUp& settings,
                                    const ParticleSet<Dim>& initial, double g, double n0,
                                    const Vector<Dim>& lower, const Vector<Dim>& upper)
    : BlowUpDetector(settings, initial, g, n0) {
    lower_ = lower;
    upper_ = upper;
}

template <int Dim>
std::optional<std::string> BlowUpDetector<Dim>::check(const ParticleSet<Dim>& set) const {
    const auto& x = set.positions();
    const auto& u = set.velocities();
    const auto& p = set.pressure();
    const auto& n = set.numberDensity();
    const double u2max = maxVelocity_ * maxVelocity_;
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (!x[i].allFinite() || !u[i].allFinite() || !std::isfinite(p[i])) {
            return fmt::format("particle {} ({}) has a non-finite position, velocity or pressure",
                               particleName(set, i), name(set.kinds()[i]));
        }
        if (set.kinds()[i] != ParticleKind::fluid) {
            continue;
        }
        if (u[i].squaredNorm() > u2max) {
            return fmt::format("fluid particle {} at {} has speed {:.4g} m/s, above the limit "
                               "{:.4g} m/s (controlDict blowUp.maxVelocity)",
                               particleName(set, i), at<Dim>(x[i]), u[i].norm(), maxVelocity_);
        }
        if (outside(x[i])) {
            return fmt::format("fluid particle {} left the domain box {} - {} at {}",
                               particleName(set, i), at<Dim>(lower_), at<Dim>(upper_),
                               at<Dim>(x[i]));
        }
        if (n[i] > maxDensity_) {
            return fmt::format("fluid particle {} at {} has number density {:.4g}, above {:.4g} "
                               "(controlDict blowUp.maxNumberDensityRatio x n0): particles "
                               "collapsed onto each other",
                               particleName(set, i), at<Dim>(x[i]), n[i], maxDensity_);
        }
    }
    return std::nullopt;
}

template <int Dim>
typename BlowUpDetector<Dim>::Removed
BlowUpDetector<Dim>::removeOutside(ParticleSet<Dim>& set) const {
    Removed removed;
    const auto& x = set.positions();
    const auto& kinds = set.kinds();
    const auto leaves = [&](std::size_t i) {
        return kinds[i] == ParticleKind::fluid && outside(x[i]);
    };
    // Every step scans; only a step that removes something builds the list of the others.
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (leaves(i) && removed.count++ == 0) {
            removed.first = fmt::format("particle {} at {}", particleName(set, i), at<Dim>(x[i]));
        }
    }
    if (removed.count == 0) {
        return removed;
    }
    kept_.clear();
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (!leaves(i)) {
            kept_.push_back(static_cast<Index>(i));
        }
    }
    set.keep(kept_);
    return removed;
}

template class BlowUpDetector<2>;
template class BlowUpDetector<3>;

} // namespace mps
