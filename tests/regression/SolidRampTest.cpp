// Fixed solids: the dam-break surge running up a ramp never crosses its sloped face.

#include "ScratchCase.hpp"

#include <cmath>

using namespace mps;
using mps::test::ScratchCase;

TEST(SolidRamp, SurgeRunsUpTheSlopeWithoutAnyParticleCrossingIt) {
    ScratchCase c(test::sourceDir() / "tutorials/damBreak");
    c.edit("system/mpsSchemes.yaml", "particleSpacing: 0.0073", "particleSpacing: 0.0146");
    c.edit("system/controlDict.yaml", "endTime: 1.0 ", "endTime: 0.8 ");
    // A ramp against the right wall, rising 0.2 m over 0.234 m (40.5 degrees).
    c.append("system/generateParticlesDict.yaml",
             "\nsolids:\n  ramp:\n    type: polygon\n"
             "    vertices: [[0.35, 0], [0.584, 0], [0.584, 0.2]]\n");
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    const double l0 = 0.0146;
    const double slope = 0.2 / 0.234;
    const double cosine = 1.0 / std::sqrt(1.0 + slope * slope);
    double highestOnRamp = 0.0;
    for (int k = 1; k <= 16; ++k) {
        const double t = 0.05 * k;
        const auto set = c.at(t);
        for (std::size_t i = 0; i < set.size(); ++i) {
            if (set.kinds()[i] != ParticleKind::fluid) {
                continue;
            }
            const auto& x = set.positions()[i];
            // Depth of the centre below the sloped face (positive: inside the ramp).
            const double inside = (slope * (x.x() - 0.35) - x.y()) * cosine;
            // The face's wall particles sit up to a spacing inside the line (a staircase), the
            // water's up to half a spacing from them: a particle deeper than l0 went through.
            EXPECT_LT(inside, l0) << "t = " << t << ": fluid particle " << i << " at (" << x.x()
                                  << ", " << x.y() << ") is inside the ramp";
            if (x.x() > 0.4) {
                highestOnRamp = std::max(highestOnRamp, x.y());
            }
        }
    }
    // The surge does run up the ramp (to above its middle), so the check saw water on it.
    EXPECT_GT(highestOnRamp, 0.1);
}
