#include "pressure/DummyPressure.hpp"

#include "core/Error.hpp"

#include <fmt/core.h>

namespace mps {

template <int Dim>
std::size_t DummyPressure<Dim>::apply(std::span<const Vector<Dim>> x,
                                      std::span<const ParticleKind> kinds,
                                      std::span<const std::uint8_t> surface,
                                      const NeighbourList& list, std::span<double> p) {
    const std::size_t n = list.size();
    if (x.size() != n || kinds.size() != n || surface.size() != n || p.size() != n) {
        throw Error(fmt::format("dummy pressure: fields of {}, {}, {}, {} values for {} particles",
                                x.size(), kinds.size(), surface.size(), p.size(), n));
    }
    // Sources of pass 1 are the wall-like particles (pass 0); pass k uses dummies set before k.
    pass_.resize(n);
    increment_.resize(n);
    std::size_t pending = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const bool dummy = kinds[i] == ParticleKind::dummy;
        pass_[i] = isWallLike(kinds[i]) ? 0 : -1;
        increment_[i] = isWallLike(kinds[i]) && !surface[i];
        pending += dummy;
    }
    for (int pass = 1; pending > 0; ++pass) {
        std::size_t set = 0;
        for (std::size_t d = 0; d < n; ++d) {
            if (kinds[d] != ParticleKind::dummy || pass_[d] >= 0) {
                continue;
            }
            const auto neighbours = list.of(d);
            const auto distances = list.distancesOf(d);
            Index source = -1;
            double nearest = 0.0;
            for (std::size_t q = 0; q < neighbours.size(); ++q) {
                const int from = pass_[static_cast<std::size_t>(neighbours[q])];
                // Rows are in increasing index order: strict < keeps the lowest index on ties.
                if (from >= 0 && from < pass && (source < 0 || distances[q] < nearest)) {
                    source = neighbours[q];
                    nearest = distances[q];
                }
            }
            if (source < 0) {
                continue;
            }
            const auto s = static_cast<std::size_t>(source);
            p[d] = p[s];
            increment_[d] = increment_[s];
            if (rule_ == Rule::hydrostatic && increment_[s]) {
                p[d] +=
                    rho_ * g_.dot(list.periodicity.minimumImage<Dim>(x[s], x[d])); // grad p = rho g
            }
            pass_[d] = pass;
            ++set;
        }
        if (set == 0) {
            break;
        }
        pending -= set;
    }
    for (std::size_t d = 0; d < n; ++d) {
        if (kinds[d] == ParticleKind::dummy && pass_[d] < 0) {
            p[d] = 0.0;
        }
    }
    return pending;
}

template class DummyPressure<2>;
template class DummyPressure<3>;

} // namespace mps
