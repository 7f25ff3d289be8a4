// The Taylor-Green tutorial (tutorials/taylorGreen: periodic unit square, U = 1 m/s, Re = 100,
// 100 x 100 particles, the corrected standard gradient and Lind's shifting) to t = 0.5 s: its
// figures against the exact vortex, pinned (docs/validation-taylorGreen.md). Measured on this
// build: energyError -5.0% and velocityError 7.3% at 0.5 s. The energy band, +-1.2 points, holds
// the figure as the numerics stand and excludes the next-best settings of the tutorial's
// studySchemes (-6.4% to -8.1% at 0.5 s); the velocity band is +-2 points. The run gives the same
// bits on one and two threads, so the bands do not have to absorb noise.

#include "ScratchCase.hpp"

#include <string>

using namespace mps;
using mps::test::csvRows;
using mps::test::ScratchCase;

TEST(TaylorGreenTutorial, KeepsItsEnergyAndVelocityFiguresToHalfASecond) {
    ScratchCase c(test::sourceDir() / "tutorials/taylorGreen");
    c.edit("system/controlDict.yaml", "endTime: 1.0 ", "endTime: 0.5 ");
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    const auto rows = csvRows(c.read("postProcessing/vortex/0/vortex.csv"));
    ASSERT_FALSE(rows.empty());
    // time, kinetic, exactKinetic, energyError, velocityError, pressureError
    const auto& r = rows.back();
    ASSERT_EQ(r.size(), 6u);
    EXPECT_NEAR(r[0], 0.5, 1e-9);
    EXPECT_NEAR(r[3], -0.050, 0.012);
    EXPECT_NEAR(r[4], 0.073, 0.02);
    // the numerical part of the decay is a loss: never more energy than the exact vortex's
    EXPECT_LT(r[1], r[2]);
}
