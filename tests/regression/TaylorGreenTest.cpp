// The Taylor-Green tutorial (tutorials/taylorGreen: periodic unit square, U = 1 m/s, Re = 100,
// 100 x 100 particles, the corrected standard gradient and Lind's shifting) to t = 0.5 s: its
// figures against the exact vortex, pinned (docs/validation-taylorGreen.md). Measured on this
// build: energyError -5.0% and velocityError 7.3% at 0.5 s. The energy band, +-1.2 points, holds
// the figure as the numerics stand and excludes the next-best settings of the tutorial's
// studySchemes (-6.4% to -8.1% at 0.5 s); the velocity band is +-2 points. The run gives the same
// bits on one and two threads, so the bands do not have to absorb noise.

#include "ScratchCase.hpp"

#include <cstdio>
#include <string>

using namespace mps;
using mps::test::ScratchCase;

namespace {

struct Row {
    double time = 0.0, kinetic = 0.0, exactKinetic = 0.0, energyError = 0.0, velocityError = 0.0,
           pressureError = 0.0;
};

//- The last row of the taylorGreen table.
Row lastRow(const std::string& table) {
    Row last;
    std::size_t start = 0;
    while (start < table.size()) {
        const std::size_t end = std::min(table.find('\n', start), table.size());
        const std::string line = table.substr(start, end - start);
        Row r;
        if (!line.empty() && line[0] != '#' &&
            std::sscanf(line.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf", &r.time, &r.kinetic,
                        &r.exactKinetic, &r.energyError, &r.velocityError, &r.pressureError) == 6) {
            last = r;
        }
        start = end + 1;
    }
    return last;
}

} // namespace

TEST(TaylorGreenTutorial, KeepsItsEnergyAndVelocityFiguresToHalfASecond) {
    ScratchCase c(test::sourceDir() / "tutorials/taylorGreen");
    c.edit("system/controlDict.yaml", "endTime: 1.0 ", "endTime: 0.5 ");
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    const Row r = lastRow(c.read("postProcessing/vortex/0/vortex.csv"));
    EXPECT_NEAR(r.time, 0.5, 1e-9);
    EXPECT_NEAR(r.energyError, -0.050, 0.012);
    EXPECT_NEAR(r.velocityError, 0.073, 0.02);
    // the numerical part of the decay is a loss: never more energy than the exact vortex's
    EXPECT_LT(r.kinetic, r.exactKinetic);
}
