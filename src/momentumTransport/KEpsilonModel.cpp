#include "momentumTransport/KEpsilonModel.hpp"

#include "core/Parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

namespace mps {

namespace {

const std::array<std::string, 2> invariants{"magnitude", "shear"};

// eqs (13), (20): <lap k>_i and <lap eps>_i in one pass over the neighbours (same pairs, same
// weights, re_lap), over fluid neighbours only (no flux through walls)
template <int Dim>
void fluidLaplacians(const ParticleSet<Dim>& set, const Neighbourhood<Dim>& pairs,
                     const std::vector<double>& k, const std::vector<double>& eps,
                     std::vector<double>& lapK, std::vector<double>& lapEps) {
    const auto& kinds = set.kinds();
    const auto& lap = pairs.discretisation().laplacian();
    const double factor = 2.0 * Dim / (lap.lambda * lap.n0); // eq (8)
    lapK.assign(set.size(), 0.0);
    lapEps.assign(set.size(), 0.0);
    pairs.require(Neighbourhood<Dim>::laplacian, "k-epsilon diffusion");
    parallelFor(set.size(), [&](std::size_t i) {
        if (kinds[i] != ParticleKind::fluid) {
            return; // next particle
        }
        double sumK = 0.0;
        double sumEps = 0.0;
        pairs.forLaplacianPairs(i, [&](std::size_t j, double w) {
            if (kinds[j] == ParticleKind::fluid) {
                sumK += (k[j] - k[i]) * w;
                sumEps += (eps[j] - eps[i]) * w;
            }
        });
        lapK[i] = factor * sumK;
        lapEps[i] = factor * sumEps;
    });
}

} // namespace

template <int Dim>
KEpsilonModel<Dim>::KEpsilonModel(const Dictionary& dict, const MomentumTransportContext<Dim>& ctx)
    : EddyViscosityModel<Dim>(dict, ctx), initialK_(dict.get("initialK", Range::positive())),
      initialEpsilon_(dict.get("initialEpsilon", Range::positive())),
      invariant_(
          strainInvariantFromName(dict.getChoiceOrDefault("strainRate", invariants, "magnitude"))) {
    // Launder & Spalding (1974), as the paper lists them
    c_.cMu = dict.getOrDefault("cMu", c_.cMu, Range::positive());
    c_.sigmaK = dict.getOrDefault("sigmaK", c_.sigmaK, Range::positive());
    c_.sigmaEpsilon = dict.getOrDefault("sigmaEpsilon", c_.sigmaEpsilon, Range::positive());
    c_.c1 = dict.getOrDefault("C1", c_.c1, Range::positive());
    c_.c2 = dict.getOrDefault("C2", c_.c2, Range::positive());
    c_.kMin = dict.getOrDefault("kMin", c_.kMin, Range::positive());
    c_.epsilonMin = dict.getOrDefault("epsilonMin", c_.epsilonMin, Range::positive());
}

template <int Dim>
void KEpsilonModel<Dim>::allocateFields(ParticleSet<Dim>& set) const {
    // A restart reads k and epsilon back from its particles; a fresh start takes the initial
    // values (0 in a field read from the file means "not set": the positivity floors forbid 0).
    for (auto [field, value] : {std::pair{kField, initialK_}, {epsilonField, initialEpsilon_}}) {
        const bool had = set.hasScalarField(field);
        auto& values = set.addScalarField(field, value);
        if (had) {
            for (auto& v : values) {
                v = v > 0.0 ? v : value;
            }
        }
    }
    EddyViscosityModel<Dim>::allocateFields(set);
    auto& nut = set.scalarField(nutField);
    const auto& k = set.scalarField(kField);
    const auto& eps = set.scalarField(epsilonField);
    parallelFor(set.size(), [&](std::size_t i) {
        nut[i] = set.kinds()[i] == ParticleKind::fluid ? c_.cMu * k[i] * k[i] / eps[i] : 0.0;
    });
}

template <int Dim>
void KEpsilonModel<Dim>::correct(ParticleSet<Dim>& set, const Neighbourhood<Dim>& pairs,
                                 double dt) {
    const std::size_t n = set.size();
    const auto& kinds = set.kinds();
    moving_.resize(n);
    parallelFor(n, [&](std::size_t i) { moving_[i] = kinds[i] != ParticleKind::dummy; });
    strain_.resize(n);
    strainRate<Dim>(set.positions(), set.velocities(), moving_, pairs, invariant_, strain_);

    auto& k = set.scalarField(kField);
    auto& eps = set.scalarField(epsilonField);
    auto& nut = set.scalarField(nutField);
    fluidLaplacians(set, pairs, k, eps, lapK_, lapEpsilon_);
    production_.assign(n, 0.0);
    const double nu = this->ctx_.transport.nu;
    const double sqrtCmu = std::sqrt(c_.cMu);
    parallelFor(n, [&](std::size_t i) {
        if (kinds[i] != ParticleKind::fluid) {
            nut[i] = 0.0;
            return; // next particle
        }
        const double ki = k[i];
        const double ei = eps[i];
        const double s = strain_[i];
        // eq (16): P = min(sqrt(c_mu), c_mu S k / eps) k S
        const double p = std::min(sqrtCmu, c_.cMu * s * ki / ei) * ki * s;
        production_[i] = p;
        const double nuT = c_.cMu * ki * ki / ei;                                // eq (11)
        const double diffusionK = (nu + nuT / c_.sigmaK) * lapK_[i];             // eqs (13)-(14)
        const double diffusionE = (nu + nuT / c_.sigmaEpsilon) * lapEpsilon_[i]; // eqs (20)-(21)
        const double rate = ei / ki;
        // eq (13) with the sink implicit: k' = (k + dt (P + D)) / (1 + dt eps/k)
        k[i] = std::max(c_.kMin, (ki + dt * (p + diffusionK)) / (1.0 + dt * rate));
        // eq (20) with the sink implicit
        eps[i] = std::max(c_.epsilonMin,
                          (ei + dt * (c_.c1 * rate * p + diffusionE)) / (1.0 + dt * c_.c2 * rate));
        nut[i] = c_.cMu * k[i] * k[i] / eps[i]; // eq (11)
    });
}

template class KEpsilonModel<2>;
template class KEpsilonModel<3>;

namespace {

template <int Dim>
std::unique_ptr<MomentumTransportModel<Dim>>
makeKEpsilon(const Dictionary& dict, const MomentumTransportContext<Dim>& ctx) {
    return std::make_unique<KEpsilonModel<Dim>>(dict, ctx);
}

constexpr const char* kEpsilonDescription =
    "k-epsilon, eqs (11)-(21): per-particle k and epsilon, production limited by eq (16)";

RegisterModel<MomentumTransportModel<2>::Registry> kEpsilon2{
    {"kEpsilon", {"kepsilon"}, kEpsilonDescription, makeKEpsilon<2>}};
RegisterModel<MomentumTransportModel<3>::Registry> kEpsilon3{
    {"kEpsilon", {"kepsilon"}, kEpsilonDescription, makeKEpsilon<3>}};

} // namespace

} // namespace mps
