#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "neighbourSearch/PairDisplacement.hpp"
#include "neighbourSearch/PairsWithin.hpp"
#include "particles/Lattice.hpp"
#include "pressure/PressureSource.hpp"

#include <array>
#include <fmt/core.h>
#include <string>
#include <string_view>

namespace mps {

namespace {

constexpr Range relaxationRange{0.0, 1.0, true, false};

//- Khayyer & Gotoh 2009 (Coastal Eng. 56:419), the higher-order source HS: the time derivative
//  of the number density taken analytically with the predicted velocities,
//    Dn_i/Dt = sum_j w'(r_ij) (r_ij . u_ij) / r_ij       (r_ij = x_j - x_i, u_ij = u_j - u_i)
//    b_i = (Dn_i/Dt)* / (N dt) + gamma (n^k_i - n0) / (n0 dt^2)
//  at x*, u*, over every particle kind within re_n (docs/numerics-pressure.md, "Sources"). The
//  second term (gamma = `densityRelaxation`) holds the density that a rate source alone lets
//  drift, as in `mixed`. N = `normalisation`: `lattice` (default) is -sum_j w'(r_j) r_j / d on the
//  case's lattice, so that a uniform compression u = -c (x - x_c) gives b = d c / dt exactly;
//  `n0`, the printed form, over-weights it by 42% for KF5 at 2.1 l0 (numerics-pressure.md).
template <int Dim>
class HigherOrderSource final : public PressureSource<Dim> {
public:
    HigherOrderSource(double densityRelaxation, std::string_view normalisation)
        : densityRelaxation_(densityRelaxation), latticeNormalisation_(normalisation == "lattice") {
    }

    void compute(const PressureSourceInput<Dim>& in, std::span<double> b) override {
        const std::size_t n = in.set.size();
        if (b.size() != n || in.nPrevious.size() != n || !(in.dt > 0.0) || !(in.n0() > 0.0)) {
            throw Error(fmt::format("pressure source higherOrder: {} values and {} previous "
                                    "number densities for {} particles, dt = {}, n0 = {}",
                                    b.size(), in.nPrevious.size(), n, in.dt, in.n0()));
        }
        const auto& discretisation = in.pairs.discretisation();
        const double re = discretisation.numberDensity().re;
        const double rateFactor = 1.0 / (normaliser(discretisation) * in.dt);
        const double densityFactor = densityRelaxation_ / (in.n0() * in.dt * in.dt);
        const auto& x = in.set.positions();
        const auto& u = in.set.velocities();
        const auto& kinds = in.set.kinds();
        const NeighbourList& list = in.pairs.list();
        discretisation.withKernel([&](const auto& kernel) {
            withPairDisplacement<Dim>(list, [&](const auto& delta) {
                parallelFor(n, [&](std::size_t i) {
                    if (kinds[i] == ParticleKind::dummy) {
                        b[i] = 0.0;
                        return;
                    }
                    double rate = 0.0;
                    detail::forPairsWithin<Dim>(
                        list, x, i, re, delta, [&](std::size_t j, double r, const Vector<Dim>& e) {
                            // KG2009: w'(r) (r_ij . u_ij) / r
                            rate += kernel.derivative(r, re) * e.dot(u[j] - u[i]);
                        });
                    // KG2009 HS, with the density term of Tanaka & Masunaga 2010
                    b[i] = rateFactor * rate + densityFactor * (in.nPrevious[i] - in.n0());
                });
            });
        });
    }

    bool needsPreviousNumberDensity() const override { return true; }
    std::string name() const override { return "higherOrder"; }

private:
    //- N of the rate term: -sum_j w'(r_j) r_j / d on the lattice, or n0.
    double normaliser(const Discretisation<Dim>& discretisation) {
        if (!latticeNormalisation_) {
            return discretisation.numberDensity().n0;
        }
        if (latticeSum_ == 0.0) {
            const Kernel& kernel = discretisation.kernel();
            const double re = discretisation.numberDensity().re;
            double sum = 0.0;
            forEachLatticeNeighbour<Dim>(discretisation.lattice(), discretisation.spacing(), re,
                                         [&](const Vector<Dim>& r) {
                                             const double length = r.norm();
                                             sum -= kernel.derivative(length, re) * length;
                                         });
            if (!(sum > 0.0)) {
                throw Error(fmt::format("pressure source higherOrder: the kernel {} has no slope "
                                        "on the lattice within re_n (sum of -w'(r) r = {}); use "
                                        "normalisation: n0 or another kernel",
                                        kernel.name(), sum));
            }
            latticeSum_ = sum / Dim;
        }
        return latticeSum_;
    }

    double densityRelaxation_;
    bool latticeNormalisation_;
    double latticeSum_ = 0.0; // -sum_j w'(r_j) r_j / d on the lattice, once
};

template <int Dim>
typename PressureSource<Dim>::Registry::Entry higherOrderEntry() {
    return {"higherOrder",
            {"HS", "khayyerGotoh"},
            "Khayyer & Gotoh 2009: (1/(N dt)) sum w'(r) r_ij.u_ij/r + gamma (n^k - n0)/(n0 dt^2); "
            "coefficients densityRelaxation (gamma, 0.01), normalisation (lattice | n0)",
            [](const Dictionary& coeffs) {
                const double relaxation =
                    coeffs.getOrDefault("densityRelaxation", 0.01, relaxationRange);
                const std::array<std::string, 2> normalisations{"lattice", "n0"};
                const std::string normalisation =
                    coeffs.getChoiceOrDefault("normalisation", normalisations, "lattice");
                return std::make_unique<HigherOrderSource<Dim>>(relaxation, normalisation);
            }};
}

RegisterModel<PressureSource<2>::Registry> registerHigherOrder2{higherOrderEntry<2>()};
RegisterModel<PressureSource<3>::Registry> registerHigherOrder3{higherOrderEntry<3>()};

} // namespace

} // namespace mps
