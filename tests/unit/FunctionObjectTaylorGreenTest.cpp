// Function object taylorGreen on particle sets built from the exact vortex, and on one whose
// velocity and pressure are off by known amounts.

#include "FunctionObjectTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "functionObjects/TaylorGreenError.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <numbers>

using mps::Dictionary;
using mps::ParticleKind;
using mps::ParticleSet;
using mps::TaylorGreenError;
using mps::TaylorGreenVortex;
using mps::Vector;
using mps::test::ScopedTempDir;

namespace {

constexpr double rho = 1000.0;
constexpr double nu = 0.01;
constexpr int sites = 16; // along each axis of the unit square

//- The exact vortex (U = 2, L = 1) at time t on a 16 x 16 lattice, with `velocityScale` times its
//  velocity and `pressureScale` times its pressure plus 123 Pa (a constant the measure ignores);
//  a wall particle that must not count.
ParticleSet<2> vortexAt(double t, double velocityScale = 1.0, double pressureScale = 1.0) {
    const TaylorGreenVortex vortex(2.0, 1.0);
    ParticleSet<2> set;
    for (int j = 0; j < sites; ++j) {
        for (int i = 0; i < sites; ++i) {
            const Vector<2> x((i + 0.5) / sites, (j + 0.5) / sites);
            set.add(ParticleKind::fluid, x, velocityScale * vortex.velocity<2>(x, t, nu),
                    pressureScale * vortex.pressure<2>(x, t, nu, rho) + 123.0);
        }
    }
    set.add(ParticleKind::wall, Vector<2>(0.5, -0.1), Vector<2>(50.0, 0.0), 1.0e9);
    return set;
}

TaylorGreenError<2> measureIn(const ScopedTempDir& dir) {
    auto context = mps::test::functionObjectContext(dir, 1.0 / sites, rho, 0.0);
    context.nu = nu;
    return TaylorGreenError<2>(
        "tg", Dictionary::fromString("velocity: 2.0\nwavelength: 1.0\n", "f.yaml"), context);
}

} // namespace

TEST(FunctionObjectTaylorGreen, TheExactVortexHasNoError) {
    ScopedTempDir dir;
    const auto tg = measureIn(dir);
    for (const double t : {0.0, 0.5, 2.0}) {
        const auto m = tg.measure(vortexAt(t), t);
        // E* = U^2 F^2 / 4 with F = exp(-8 pi^2 nu t): the lattice's mean is exact
        const double f = std::exp(-8.0 * std::numbers::pi * std::numbers::pi * nu * t);
        EXPECT_NEAR(m.exactKinetic, f * f, 1e-14);
        EXPECT_NEAR(m.kinetic, m.exactKinetic, 1e-13);
        EXPECT_NEAR(m.energyError, 0.0, 1e-12);
        EXPECT_NEAR(m.velocityError, 0.0, 1e-14);
        EXPECT_NEAR(m.pressureError, 0.0, 1e-12);
    }
}

TEST(FunctionObjectTaylorGreen, ErrorsOfAScaledFieldAreTheScale) {
    ScopedTempDir dir;
    const auto tg = measureIn(dir);
    const double t = 0.3;
    const auto m = tg.measure(vortexAt(t, 0.9, 1.5), t);
    EXPECT_NEAR(m.energyError, 0.81 - 1.0, 1e-12); // E scales as the velocity squared
    EXPECT_NEAR(m.velocityError, 0.1, 1e-12);
    // (p - mean) is 1.5 (p* - mean p*): the RMS of 0.5 (p* - mean) over rho U^2 F^2 / 2; the
    // RMS of cos 2kx + cos 2ky over the lattice is 1, of p* - mean p* rho U^2 F^2 / 4
    EXPECT_NEAR(m.pressureError, 0.5 * 0.5, 1e-12);
}
