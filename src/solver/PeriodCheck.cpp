#include "solver/PeriodCheck.hpp"

#include "core/Error.hpp"

#include <fmt/core.h>

namespace mps {

template <int Dim>
void checkInsidePeriod(const ParticleSet<Dim>& set, const Periodicity& periodicity,
                       const std::string& where) {
    static constexpr const char* axisNames = "xyz";
    for (int d = 0; d < Dim; ++d) {
        if (!periodicity.along(d)) {
            continue;
        }
        const auto k = static_cast<std::size_t>(d);
        const double lo = periodicity.lower[k];
        const double hi = lo + periodicity.length[k];
        for (std::size_t i = 0; i < set.size(); ++i) {
            const double v = set.positions()[i][d];
            if (v < lo || v >= hi) {
                throw Error(fmt::format(
                    "{}: particle {} ({}) is at {} = {}, outside the period [{}, {}) of "
                    "tank.periodic (system/generateParticlesDict.yaml): a periodic axis has no "
                    "walls at its ends; regenerate the particles (mpsGenerateParticles)",
                    where, i, name(set.kinds()[i]), axisNames[k], v, lo, hi));
            }
        }
    }
}

template void checkInsidePeriod(const ParticleSet<2>&, const Periodicity&, const std::string&);
template void checkInsidePeriod(const ParticleSet<3>&, const Periodicity&, const std::string&);

} // namespace mps
