#pragma once

#include "core/Types.hpp"

#include <cmath>
#include <numbers>

namespace mps {

//- The Taylor-Green vortex (Taylor & Green 1937), an exact solution of the incompressible
//  Navier-Stokes equations on a periodic square of side L (a period along x and y; in 3D the
//  same flow at every z), for the accuracy tests of the operators (docs/validation-taylorGreen.md):
//    u = -U cos(k x) sin(k y) F,  v = U sin(k x) cos(k y) F,
//    p = -rho U^2 / 4 (cos(2 k x) + cos(2 k y)) F^2,   k = 2 pi / L,  F = exp(-2 k^2 nu t),
//  x, y measured from `origin`. The kinetic energy decays as F^2 = exp(-16 pi^2 nu t / L^2)
//  (Re = U L / nu: exp(-16 pi^2 t / Re) with U = L = 1).
class TaylorGreenVortex {
public:
    TaylorGreenVortex(double velocity, double wavelength, double originX = 0.0,
                      double originY = 0.0)
        : velocity_(velocity), k_(2.0 * std::numbers::pi / wavelength), x0_(originX), y0_(originY) {
    }

    double velocityScale() const { return velocity_; }
    double wavelength() const { return 2.0 * std::numbers::pi / k_; }

    //- F(t) = exp(-2 k^2 nu t), the velocity's decay.
    double decay(double time, double nu) const { return std::exp(-2.0 * k_ * k_ * nu * time); }

    template <int Dim>
    Vector<Dim> velocity(const Vector<Dim>& x, double time, double nu) const {
        const double kx = k_ * (x[0] - x0_);
        const double ky = k_ * (x[1] - y0_);
        const double scale = velocity_ * decay(time, nu);
        Vector<Dim> u = Vector<Dim>::Zero();
        u[0] = -scale * std::cos(kx) * std::sin(ky);
        u[1] = scale * std::sin(kx) * std::cos(ky);
        return u;
    }

    template <int Dim>
    double pressure(const Vector<Dim>& x, double time, double nu, double rho) const {
        const double f = decay(time, nu);
        const double kx = k_ * (x[0] - x0_);
        const double ky = k_ * (x[1] - y0_);
        return -0.25 * rho * velocity_ * velocity_ * f * f *
               (std::cos(2.0 * kx) + std::cos(2.0 * ky));
    }

private:
    double velocity_;
    double k_;
    double x0_, y0_;
};

} // namespace mps
