#include "core/Parallel.hpp"
#include "neighbourSearch/PairDisplacement.hpp"
#include "neighbourSearch/PairsWithin.hpp"
#include "shifting/ParticleShifting.hpp"

namespace mps {

namespace {

//- Lind, Xu, Stansby & Rogers (2012), the Fickian form dr_i = -D_i grad C_i of the
//  concentration C = n/n0, with the velocity-scaled D_i = A h |u_i| dt of Skillen et al.
//  (2013, eq 13) and h = re/2 (the cubic spline's h for support re; an MPS kernel has no h).
template <int Dim>
class FickianShifting final : public ParticleShifting<Dim> {
public:
    FickianShifting(const Dictionary& coeffs, const Discretisation<Dim>& discretisation)
        : ParticleShifting<Dim>(coeffs, discretisation),
          coefficient_(coeffs.getOrDefault("coefficient", 2.0, Range{0.0, 10.0, false, true})) {}

    std::string name() const override { return "Lind"; }

private:
    void displacements(const ParticleSet<Dim>& set, const NeighbourList& list, double dt,
                       std::span<Vector<Dim>> dr) const override {
        const auto& x = set.positions();
        const auto& u = set.velocities();
        const auto& kinds = set.kinds();
        const double re = this->radius();
        const double n0 = this->discretisation().numberDensity().n0;
        const double h = 0.5 * re;
        this->discretisation().withKernel([&](const auto& kernel) {
            withPairDisplacement<Dim>(list, [&](const auto& delta) {
                parallelFor(set.size(), [&](std::size_t i) {
                    if (kinds[i] != ParticleKind::fluid) {
                        return;
                    }
                    Vector<Dim> gradC = Vector<Dim>::Zero();
                    detail::forPairsWithin<Dim>(
                        list, x, i, re, delta, [&](std::size_t, double r, const Vector<Dim>& e) {
                            gradC -= kernel.derivative(r, re) * e; // grad_i w(r_ij) = -w'(r) e_ij
                        });
                    gradC /= n0; // Lind et al. 2012: C = n/n0
                    const double D = coefficient_ * h * u[i].norm() * dt; // Skillen et al. eq (13)
                    dr[i] = -D * gradC;                                   // Lind et al. 2012
                });
            });
        });
    }

    double coefficient_; // A
};

template <int Dim>
typename ParticleShifting<Dim>::Registry::Entry lindEntry() {
    return {"Lind",
            {"Fickian"},
            "Lind et al. 2012: dr = -A (re/2) |u| dt grad(n/n0), tangential at the surface; "
            "coefficients coefficient (A, 2), maxShift (0.1 l0), correctVelocity (true)",
            [](const Dictionary& coeffs, const Discretisation<Dim>& discretisation) {
                return std::make_unique<FickianShifting<Dim>>(coeffs, discretisation);
            }};
}

RegisterModel<ParticleShifting<2>::Registry> registerLind2{lindEntry<2>()};
RegisterModel<ParticleShifting<3>::Registry> registerLind3{lindEntry<3>()};

} // namespace

} // namespace mps
