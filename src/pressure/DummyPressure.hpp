#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/NeighbourList.hpp"
#include "particles/ParticleKind.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace mps {

//- Pressure of dummy particles, for output only: dummies are outside the pressure equation and
//  the pressure gradient, so no result depends on it.
//
//  Each dummy d takes the pressure of its nearest wall-like neighbour w in the neighbour list
//  (ties: the lowest index); with the `hydrostatic` rule it adds the hydrostatic increment
//    p_d = p_w + rho g . (x_d - x_w)
//  unless w is on the free surface (an exposed wall: no water above, so p_d = p_w = 0).
//  Dummies out of reach of every wall particle (the far corner of the dummy layers, 3 sqrt(2) l0
//  from the wall corner) take, in further passes, the value of their nearest dummy neighbour
//  set in an earlier pass, in the same way. A dummy that no pass reaches gets 0.
template <int Dim>
class DummyPressure {
public:
    enum class Rule { nearestWall, hydrostatic };

    DummyPressure(Rule rule, double rho, const Vector<Dim>& g) : rule_(rule), rho_(rho), g_(g) {}

    //- Set p for every dummy; the other particles' p and surface flags are read. Returns the
    //  number of dummies that no pass reached.
    std::size_t apply(std::span<const Vector<Dim>> x, std::span<const ParticleKind> kinds,
                      std::span<const std::uint8_t> surface, const NeighbourList& list,
                      std::span<double> p);

    Rule rule() const { return rule_; }
    static std::string name(Rule rule) {
        return rule == Rule::nearestWall ? "nearestWall" : "hydrostatic";
    }

private:
    Rule rule_;
    double rho_;
    Vector<Dim> g_;
    std::vector<int> pass_;               // per particle: pass that set it (walls 0), or -1
    std::vector<std::uint8_t> increment_; // per particle: hydrostatic increment applies
};

} // namespace mps
