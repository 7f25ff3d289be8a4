#include "generation/ParticleGenerator.hpp"

#include "case/TankPeriodicity.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <map>

namespace mps {

namespace {

// Geometry must match the lattice to this fraction of a spacing.
constexpr double latticeTolerance = 1e-6;

// The most dummy layers a wall may have (dummyLayers), and the most particles one case may hold:
// particles are numbered by Index (32 bits).
constexpr int maxDummyLayers = 10;
constexpr long maxParticles = std::numeric_limits<Index>::max();

std::string vectorText(const auto& v) {
    std::string s = "[";
    for (int d = 0; d < v.size(); ++d) {
        s += fmt::format("{}{:.10g}", d ? ", " : "", v[d]); // 10 digits: no binary noise
    }
    return s + "]";
}

} // namespace

template <int Dim>
ParticleGenerator<Dim>::ParticleGenerator(const Dictionary& dict, const MpsSchemes<Dim>& schemes,
                                          const TransportProperties<Dim>& transport)
    : spacing_(schemes.particleSpacing), lattice_(schemes.lattice), transport_(transport) {
    // ---- tank ----
    const Dictionary tank = dict.subDict("tank");
    tank_.min = tank.get<Vector<Dim>>("min");
    tank_.max = tank.get<Vector<Dim>>("max");
    tank_.openTop = tank.getOrDefault("openTop", true);
    tank_.wallLayers = tank.getIntOrDefault("wallLayers", 2, Range::closed(1, 10));
    // Before the tank's own size checks, so that a period off the lattice is reported as such.
    tank_.periodicity =
        readTankPeriodicity<Dim>(tank, spacing_, schemes.reLargest(), schemes.particleSpacingAt);
    if (tank_.periodicity.along(Dim - 1)) {
        if (tank.found("openTop") && tank_.openTop) {
            tank.fail("openTop", "the vertical axis is periodic (tank.periodic): the tank has no "
                                 "bed and no top; remove openTop or set it false");
        }
        tank_.openTop = false;
    }
    // The tank's size is max - min: either corner may be the wrong one.
    const auto failExtent = [&](const std::string& message) {
        tank.failPair("max", "min",
                      fmt::format("{} (min {}, max {})", message, vectorText(tank_.min),
                                  vectorText(tank_.max)));
    };
    double sites = 1.0; // lattice sites of the tank with its walls and deepest dummy layers
    for (int d = 0; d < Dim; ++d) {
        const double cells = (tank_.max[d] - tank_.min[d]) / spacing_;
        const double rounded = std::round(cells);
        if (rounded < 1) {
            failExtent(fmt::format("tank is less than one particle spacing ({}) along axis {}: "
                                   "max must be above min",
                                   spacing_, d));
        }
        sites *= rounded + 2.0 * (tank_.wallLayers + maxDummyLayers);
        if (sites > static_cast<double>(maxParticles)) {
            // Particles are numbered by 32-bit indices (Index), and the lattice is counted in
            // longs: a larger tank cannot be generated (nor held in memory: 2^31 particles).
            failExtent(fmt::format("tank size {} along axis {} is {:.3g} particle spacings ({}): "
                                   "its lattice would hold more than {} particles, the most one "
                                   "run can number; must be at most {} particles",
                                   tank_.max[d] - tank_.min[d], d, cells, spacing_, maxParticles,
                                   maxParticles));
        }
        if (std::abs(cells - rounded) > latticeTolerance * std::max(1.0, rounded)) {
            failExtent(fmt::format("tank size {} along axis {} is {} particle spacings; it must be "
                                   "a whole number so the walls sit on the lattice (change the "
                                   "tank or particleSpacing in system/mpsSchemes.yaml)",
                                   tank_.max[d] - tank_.min[d], d, cells));
        }
        tank_.interior.lower[d] = 0;
        tank_.interior.upper[d] = static_cast<long>(rounded);
    }
    if (lattice_ == Lattice::hexagonal) {
        if (tank_.periodicity.any()) {
            tank.fail("periodic", "periodic axes are not supported on the hexagonal lattice "
                                  "(lattice in system/mpsSchemes.yaml): use lattice: square");
        }
        // Odd rows are shifted by l0/2: their first and last centres sit on the side walls'
        // faces (x = min, max) and count as fluid, so the box starts one cell early.
        tank_.interior.lower[0] = -1;
        const double pitch = rowPitch(lattice_, spacing_);
        const double height = tank_.max[Dim - 1] - tank_.min[Dim - 1];
        tank_.interior.upper[Dim - 1] =
            static_cast<long>(std::floor((height - 0.5 * spacing_) / pitch + latticeTolerance)) + 1;
    }

    const int required = requiredDummyLayers(schemes.radiiInSpacings.largest(), schemes.lattice);
    const std::string dummy = tank.getOrDefault<std::string>("dummyLayers", "auto");
    if (dummy == "auto") {
        tank_.dummyLayers = required;
    } else {
        int n = -1;
        const auto [end, ec] = std::from_chars(dummy.data(), dummy.data() + dummy.size(), n);
        if (ec != std::errc() || end != dummy.data() + dummy.size() || n < 0 ||
            n > maxDummyLayers) {
            tank.fail("dummyLayers",
                      fmt::format("expected 'auto' or a whole number in [0, {}], got "
                                  "'{}'",
                                  maxDummyLayers, dummy));
        }
        tank_.dummyLayers = n;
        if (n < required) {
            // The outer wall particles would miss neighbours: their number density and pressure
            // equation would be wrong everywhere along the walls (a contradictory setting).
            tank.fail(
                "dummyLayers",
                fmt::format("{} dummy layers are fewer than the {} that the largest effective "
                            "radius ({} spacings, system/mpsSchemes.yaml) needs: set "
                            "dummyLayers: auto (or at least {})",
                            n, required, schemes.radiiInSpacings.largest(), required));
        }
    }

    // ---- fluid blocks ----
    const auto blockDicts = dict.dictList("fluid");
    if (blockDicts.empty()) {
        dict.fail("fluid", "no fluid block given");
    }
    for (const auto& b : blockDicts) {
        FluidBlock block;
        block.location = b.location();
        block.name = b.getOrDefault<std::string>("name", b.keyPath());
        block.region =
            b.selectOrDefault<typename FluidRegion<Dim>::Registry>("type", "box").factory(b);
        block.velocity = b.getOrDefault<Vector<Dim>>("velocity", Vector<Dim>::Zero());
        const std::array<std::string, 2> pressures{"zero", "hydrostatic"};
        block.pressure = b.getChoiceOrDefault("pressure", pressures, "hydrostatic") == "zero"
                             ? InitialPressure::zero
                             : InitialPressure::hydrostatic;

        checkInsideTank(b, *block.region, "fluid block", block.name);
        const Vector<Dim> lo = block.region->lowerBound();
        const Vector<Dim> hi = block.region->upperBound();
        block.wave = readInitialSurface(b, {block.name, lo[0], hi[0], lo[Dim - 1], hi[Dim - 1],
                                            tank_.max[Dim - 1], transport_.g.norm()});
        if (b.found("taylorGreen")) {
            // Taylor & Green 1937, centred on the block's lower corner (TaylorGreenVortex.hpp)
            const Dictionary v = b.subDict("taylorGreen");
            block.vortex.emplace(v.get("velocity", Range::positive()),
                                 v.get("wavelength", Range::positive()), lo[0], lo[1]);
        }
        if (block.pressure == InitialPressure::hydrostatic) {
            Vector<Dim> down = Vector<Dim>::Zero();
            down[Dim - 1] = -1.0;
            const double gNorm = transport_.g.norm();
            if (gNorm > 0 && (transport_.g / gNorm - down).norm() > 1e-12) {
                b.fail("pressure", "hydrostatic initial pressure needs gravity along the last "
                                   "axis, pointing down (g in constant/transportProperties.yaml)");
            }
        }
        blocks_.push_back(std::move(block));
    }
    readBodies(dict);
}

template <int Dim>
bool ParticleGenerator<Dim>::holds(const FluidBlock& block, const Vector<Dim>& x) {
    if (!block.wave) {
        return block.region->contains(x);
    }
    const Vector<Dim> lo = block.region->lowerBound();
    const Vector<Dim> hi = block.region->upperBound();
    for (int d = 0; d < Dim - 1; ++d) {
        if (x[d] < lo[d] || x[d] > hi[d]) {
            return false;
        }
    }
    return x[Dim - 1] >= lo[Dim - 1] && x[Dim - 1] <= hi[Dim - 1] + block.wave->elevation(x[0]);
}

template <int Dim>
void ParticleGenerator<Dim>::checkInsideTank(const Dictionary& dict, const FluidRegion<Dim>& region,
                                             const std::string& what,
                                             const std::string& name) const {
    const double tol = latticeTolerance * spacing_;
    const Vector<Dim> lo = region.lowerBound();
    const Vector<Dim> hi = region.upperBound();
    const bool below = (lo.array() < tank_.min.array() - tol).any();
    if (below || (hi.array() > tank_.max.array() + tol).any()) {
        // A box is reported at its corner; a polygon or ramp (no corners given) at its entry.
        const std::string key = below ? "min" : "max";
        dict.fail(dict.found(key) ? key : "",
                  fmt::format("{} '{}' spans {} to {}, outside the tank {} to {}", what, name,
                              vectorText(lo), vectorText(hi), vectorText(tank_.min),
                              vectorText(tank_.max)));
    }
}

template <int Dim>
void ParticleGenerator<Dim>::readBodies(const Dictionary& dict) {
    // `bodies` move (constant/dynamicMotion.yaml); `solids` are fixed walls (a ramp, a step).
    for (const bool moving : {true, false}) {
        const std::string key = moving ? "bodies" : "solids";
        if (!dict.found(key)) {
            continue;
        }
        if (!dict.isDict(key)) {
            dict.fail(key, fmt::format("expected one entry per {}: 'name: {{type: box, min: [..], "
                                       "max: [..]}}'",
                                       moving ? "body" : "solid"));
        }
        const Dictionary list = dict.subDict(key);
        for (const auto& name : list.keys()) {
            const Dictionary b = list.subDict(name);
            Body body;
            body.name = name;
            body.location = b.location();
            body.moving = moving;
            body.region =
                b.selectOrDefault<typename FluidRegion<Dim>::Registry>("type", "box").factory(b);
            body.wallLayers =
                b.getIntOrDefault("wallLayers", tank_.wallLayers, Range::closed(1, 10));
            body.dummyLayers = b.getIntOrDefault("dummyLayers", tank_.dummyLayers,
                                                 Range::closed(0, maxDummyLayers));
            checkInsideTank(b, *body.region, moving ? "body" : "solid", name);
            bodies_.push_back(std::move(body));
        }
    }
}

template <int Dim>
bool ParticleGenerator<Dim>::inBody(const typename LatticeBox<Dim>::Cell& c) const {
    const Vector<Dim> x = cellCentre(c);
    return std::any_of(bodies_.begin(), bodies_.end(),
                       [&](const Body& b) { return b.region->contains(x); });
}

template <int Dim>
long ParticleGenerator<Dim>::depthInside(const Body& body, const typename LatticeBox<Dim>::Cell& c,
                                         long limit) const {
    long depth = limit + 1;
    LatticeBox<Dim> around;
    // The hexagonal lattice's rows are sqrt(3)/2 l0 apart: reach further along them.
    const long reach = lattice_ == Lattice::square ? limit : limit + limit / 6 + 1;
    for (int d = 0; d < Dim; ++d) {
        around.lower[d] = c[d] - reach;
        around.upper[d] = c[d] + reach + 1;
    }
    const auto& in = tank_.interior;
    const Vector<Dim> x = cellCentre(c);
    around.forEach([&](const auto& o) {
        // A fixed solid continues into the tank's walls: its depth counts from the water side.
        bool inWalls = false;
        if (lattice_ == Lattice::square) {
            for (int d = 0; d < Dim; ++d) {
                inWalls = inWalls || o[d] < in.lower[d] || o[d] >= in.upper[d];
            }
        } else {
            inWalls = !insideTank(o);
        }
        if (!body.region->contains(cellCentre(o)) && !(inWalls && !body.moving)) {
            // Square: the Chebyshev distance in cells. Hexagonal: the distance in spacings,
            // rounded up, as the tank's wall layers are counted.
            const long d = lattice_ == Lattice::square
                               ? (o - c).cwiseAbs().maxCoeff()
                               : static_cast<long>(std::ceil((cellCentre(o) - x).norm() / spacing_ -
                                                             latticeTolerance));
            depth = std::min(depth, d);
        }
    });
    return depth;
}

template <int Dim>
void ParticleGenerator<Dim>::addBodies(ParticleSet<Dim>& set) const {
    if (bodies_.empty()) {
        return;
    }
    const bool anyMoving =
        std::any_of(bodies_.begin(), bodies_.end(), [](const Body& b) { return b.moving; });
    std::vector<double>* id = anyMoving ? &set.addScalarField(bodyFieldName, 0.0) : nullptr;
    int movingBodies = 0;
    for (std::size_t b = 0; b < bodies_.size(); ++b) {
        const auto& body = bodies_[b];
        const long layers = body.wallLayers + body.dummyLayers;
        movingBodies += body.moving;
        const char* what = body.moving ? "body" : "solid";
        std::size_t walls = 0;
        std::size_t dummies = 0;
        tank_.interior.forEach([&](const auto& c) {
            const Vector<Dim> x = cellCentre(c);
            if (!insideTank(c) || !body.region->contains(x)) {
                return;
            }
            for (std::size_t other = 0; other < b; ++other) {
                if (bodies_[other].region->contains(x)) {
                    throw Error(
                        fmt::format("{}: {} '{}' overlaps {} '{}' ({}) at {}", body.location, what,
                                    body.name, bodies_[other].moving ? "body" : "solid",
                                    bodies_[other].name, bodies_[other].location, vectorText(x)));
                }
            }
            const long depth = depthInside(body, c, layers);
            if (depth > layers) {
                return; // hollow: deeper than any neighbourhood reaches
            }
            const bool wall = depth <= body.wallLayers;
            const auto wallKind = body.moving ? ParticleKind::movingBody : ParticleKind::wall;
            set.add(wall ? wallKind : ParticleKind::dummy, x);
            if (body.moving) {
                id->back() = static_cast<double>(movingBodies);
            }
            ++(wall ? walls : dummies);
        });
        if (walls == 0) {
            throw Error(fmt::format("{}: {} '{}' holds no particle: it is smaller than one "
                                    "particle spacing ({})",
                                    body.location, what, body.name, spacing_));
        }
        Log::info("{} '{}': {} {}wall particles in {} layers, {} dummy particles in {} layers",
                  what, body.name, walls, body.moving ? "moving " : "", body.wallLayers, dummies,
                  body.dummyLayers);
    }
}

template <int Dim>
Vector<Dim> ParticleGenerator<Dim>::cellCentre(const typename LatticeBox<Dim>::Cell& c) const {
    if (lattice_ == Lattice::square) {
        return tank_.min + spacing_ * (c.template cast<double>().array() + 0.5).matrix();
    }
    Vector<Dim> x = tank_.min;
    x[0] += spacing_ * (static_cast<double>(c[0]) + 0.5 + rowOffset(lattice_, 1.0, c[1]));
    x[1] += spacing_ * (0.5 + rowPitch(lattice_, 1.0) * static_cast<double>(c[1]));
    return x;
}

template <int Dim>
bool ParticleGenerator<Dim>::insideTank(const typename LatticeBox<Dim>::Cell& c) const {
    if (lattice_ == Lattice::square) {
        return true;
    }
    const double tol = latticeTolerance * spacing_;
    const Vector<Dim> x = cellCentre(c);
    return (x.array() >= tank_.min.array() - tol).all() &&
           (x.array() <= tank_.max.array() + tol).all();
}

template <int Dim>
double ParticleGenerator<Dim>::halfRowPitch() const {
    return 0.5 * rowPitch(lattice_, spacing_);
}

template <int Dim>
ParticleSet<Dim> ParticleGenerator<Dim>::generate() const {
    ParticleSet<Dim> set;

    // ---- fluid: each interior cell belongs to at most one block ----
    std::map<long, std::size_t> owner; // linear cell index -> block
    const auto& in = tank_.interior;
    auto linear = [&](const typename LatticeBox<Dim>::Cell& c) {
        long k = 0;
        for (int d = Dim - 1; d >= 0; --d) {
            k = k * (in.upper[d] - in.lower[d]) + (c[d] - in.lower[d]);
        }
        return k;
    };
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
        const auto& block = blocks_[b];
        std::vector<typename LatticeBox<Dim>::Cell> cells;
        std::size_t carved = 0;
        in.forEach([&](const auto& c) {
            if (insideTank(c) && holds(block, cellCentre(c))) {
                if (inBody(c)) {
                    ++carved; // a body displaces the fluid it is placed in
                } else {
                    cells.push_back(c);
                }
            }
        });
        if (carved > 0) {
            Log::info("fluid block '{}': {} cells inside bodies left empty", block.name, carved);
        }
        if (cells.empty()) {
            throw Error(fmt::format("{}: fluid block '{}' holds no particle: it is smaller than "
                                    "one particle spacing ({})",
                                    block.location, block.name, spacing_));
        }
        double top = -std::numeric_limits<double>::infinity();
        for (const auto& c : cells) {
            auto [it, inserted] = owner.emplace(linear(c), b);
            if (!inserted) {
                const auto& other = blocks_[it->second];
                throw Error(fmt::format("{}: fluid block '{}' overlaps fluid block '{}' ({}) at {}",
                                        block.location, block.name, other.name, other.location,
                                        vectorText(cellCentre(c))));
            }
            top = std::max(top, cellCentre(c)[Dim - 1] + halfRowPitch());
        }
        const double rhoG = transport_.rho * transport_.g.norm();
        const double bed = block.region->lowerBound()[Dim - 1];
        for (const auto& c : cells) {
            const Vector<Dim> x = cellCentre(c);
            Vector<Dim> u = block.velocity;
            double surface = top; // the block's top face
            if (block.wave) {
                surface = block.region->upperBound()[Dim - 1] + block.wave->elevation(x[0]);
                u[0] += block.wave->horizontalVelocity(x[0]);
                u[Dim - 1] += block.wave->verticalVelocity(x[0], x[Dim - 1] - bed);
            }
            // Hydrostatic start: p = rho |g| (surface - z).
            double p = block.pressure == InitialPressure::hydrostatic
                           ? rhoG * (surface - x[Dim - 1])
                           : 0.0;
            if (block.vortex) {
                u += block.vortex->template velocity<Dim>(x, 0.0, 0.0);
                p += block.vortex->template pressure<Dim>(x, 0.0, 0.0, transport_.rho);
            }
            set.add(ParticleKind::fluid, x, u, p);
        }
        Log::info("fluid block '{}': {} particles", block.name, cells.size());
    }

    addWalls(set);
    // Counted before the bodies and solids add theirs (they log their own).
    Log::info("tank: {} wall particles in {} layers, {} dummy particles in {} layers",
              set.count(ParticleKind::wall), tank_.wallLayers, set.count(ParticleKind::dummy),
              tank_.dummyLayers);
    addBodies(set);
    return set;
}

template <int Dim>
ParticleSet<Dim> ParticleGenerator<Dim>::filledTank() const {
    ParticleSet<Dim> set;
    tank_.interior.forEach([&](const auto& c) {
        if (insideTank(c)) {
            set.add(ParticleKind::fluid, cellCentre(c));
        }
    });
    addWalls(set);
    return set;
}

template <int Dim>
LatticeBox<Dim> ParticleGenerator<Dim>::outerBox() const {
    const int layers = tank_.wallLayers + tank_.dummyLayers;
    // The hexagonal lattice's rows are closer than l0: layers in l0 span more rows.
    const long rowLayers = lattice_ == Lattice::square
                               ? layers
                               : static_cast<long>(std::ceil(layers / rowPitch(lattice_, 1.0))) + 1;
    LatticeBox<Dim> outer = tank_.interior;
    for (int d = 0; d < Dim; ++d) {
        if (tank_.periodicity.along(d)) {
            continue; // no walls at a periodic axis' ends: the fluid continues across the seam
        }
        const long grow = lattice_ == Lattice::square ? layers
                          : d == Dim - 1              ? rowLayers
                                                      : layers + 1;
        outer.lower[d] -= grow;
        outer.upper[d] += (d == Dim - 1 && tank_.openTop) ? 0 : grow;
    }
    return outer;
}

template <int Dim>
typename ParticleGenerator<Dim>::SizeEstimate ParticleGenerator<Dim>::estimateSize() const {
    SizeEstimate size;
    const auto& in = tank_.interior;
    double interior = 1.0;
    double outer = 1.0;
    const auto box = outerBox();
    for (int d = 0; d < Dim; ++d) {
        interior *= static_cast<double>(in.upper[d] - in.lower[d]);
        outer *= static_cast<double>(box.upper[d] - box.lower[d]);
    }
    size.solid = outer - interior;
    size.fullTank = outer;
    // a hexagonal lattice holds 2/sqrt(3) sites per l0^2 of area
    const double perCell =
        lattice_ == Lattice::square ? 1.0 : spacing_ / rowPitch(lattice_, spacing_);
    for (const auto& block : blocks_) {
        double cells = 1.0;
        for (int d = 0; d < Dim; ++d) {
            const double low = std::max(block.region->lowerBound()[d], tank_.min[d]);
            const double high = std::min(block.region->upperBound()[d], tank_.max[d]);
            cells *= std::max(0.0, std::ceil((high - low) / spacing_ - latticeTolerance) + 1.0);
        }
        size.fluid += cells * perCell;
    }
    size.fluid = std::min(size.fluid, interior * perCell);
    return size;
}

template <int Dim>
void ParticleGenerator<Dim>::addWalls(ParticleSet<Dim>& set) const {
    // Layers around the interior at Chebyshev distance 1..wallLayers are wall, beyond dummy.
    const auto& in = tank_.interior;
    const int layers = tank_.wallLayers + tank_.dummyLayers;
    const LatticeBox<Dim> outer = outerBox();
    const double tol = latticeTolerance * spacing_;
    outer.forEach([&](const auto& c) {
        long layer = 0;
        if (lattice_ == Lattice::square) {
            for (int d = 0; d < Dim; ++d) {
                const long below = in.lower[d] - c[d];
                const long above = c[d] - (in.upper[d] - 1);
                layer = std::max({layer, below, above});
            }
        } else {
            // Hexagonal: the layer is the centre's distance outside the tank in spacings,
            // rounded up (a square lattice's layer-k centre is (k - 1/2) l0 out).
            const Vector<Dim> x = cellCentre(c);
            if (tank_.openTop && x[Dim - 1] > tank_.max[Dim - 1] + tol) {
                return;
            }
            double outside = 0.0;
            for (int d = 0; d < Dim; ++d) {
                outside = std::max({outside, tank_.min[d] - x[d], x[d] - tank_.max[d]});
            }
            layer = outside > tol ? static_cast<long>(std::ceil(outside / spacing_ - 1e-9)) : 0;
            if (layer > layers) {
                return;
            }
        }
        if (layer <= 0) {
            return; // interior cell
        }
        const bool wall = layer <= tank_.wallLayers;
        set.add(wall ? ParticleKind::wall : ParticleKind::dummy, cellCentre(c));
    });
}

template class ParticleGenerator<2>;
template class ParticleGenerator<3>;

} // namespace mps
