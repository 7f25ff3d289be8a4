#include "core/Error.hpp"
#include "pressure/FreeSurfaceCriterion.hpp"

#include <algorithm>
#include <fmt/core.h>

namespace mps {

namespace {

//- No free surface (`freeSurface: none`): for a fluid that fills its domain, a closed box or a
//  periodic one (the Taylor-Green vortex), where a particle whose number density drops below
//  beta n0 is not on a surface and must not be held at p = 0. The pressure is then fixed up to
//  a constant; the pressure equation treats the fluid as an enclosed cluster
//  (docs/numerics-pressure.md, "Enclosed clusters").
template <int Dim>
class NoFreeSurface final : public FreeSurfaceCriterion<Dim> {
public:
    void mark(const ParticleSet<Dim>& set, const Neighbourhood<Dim>&,
              std::span<std::uint8_t> surface) const override {
        if (surface.size() != set.size()) {
            throw Error(fmt::format("free-surface criterion none: {} particles and {} flags",
                                    set.size(), surface.size()));
        }
        std::fill(surface.begin(), surface.end(), std::uint8_t{0});
    }
    std::string name() const override { return "none"; }
};

template <int Dim>
typename FreeSurfaceCriterion<Dim>::Registry::Entry noneEntry() {
    return {"none",
            {},
            "no free surface: a fluid that fills a closed or periodic domain (pressure fixed up "
            "to a constant); no coefficients",
            [](const Dictionary&) { return std::make_unique<NoFreeSurface<Dim>>(); }};
}

RegisterModel<FreeSurfaceCriterion<2>::Registry> registerNone2{noneEntry<2>()};
RegisterModel<FreeSurfaceCriterion<3>::Registry> registerNone3{noneEntry<3>()};

} // namespace

} // namespace mps
