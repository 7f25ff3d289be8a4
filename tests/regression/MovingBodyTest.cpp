// Moving bodies: the Scott Russell box on a coarse lattice, and a box pushed through still water.

#include "ScratchCase.hpp"
#include "motion/ScottRussellFall.hpp"

#include <algorithm>
#include <cmath>

using namespace mps;
using mps::test::ScratchCase;

namespace {

// The tutorial at l0 = 0.03 m (the tank is a whole number of it), to 0.1 s.
void makeTinyScottRussell(ScratchCase& c) {
    c.edit("system/mpsSchemes.yaml", "particleSpacing: 0.013", "particleSpacing: 0.03");
    c.edit("system/controlDict.yaml", "endTime: 0.7 ", "endTime: 0.1 ");
    c.edit("system/controlDict.yaml", "writeInterval: 0.005 ", "writeInterval: 0.05 ");
}

// Fluid particles whose centre is inside the box [lo, hi].
std::size_t fluidInside(const ParticleSet<2>& set, const Vector<2>& lo, const Vector<2>& hi) {
    std::size_t n = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const auto& x = set.positions()[i];
        n += set.kinds()[i] == ParticleKind::fluid && (x.array() > lo.array()).all() &&
             (x.array() < hi.array()).all();
    }
    return n;
}

} // namespace

TEST(ScottRussellRegression, BoxFollowsEq33AndLiftsTheWater) {
    ScratchCase c(test::sourceDir() / "tutorials/scottRussellWaveGenerator");
    makeTinyScottRussell(c);
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    const auto start = c.at(0.0);
    const auto end = c.at(0.1);
    ASSERT_EQ(start.size(), end.size());
    const auto& id = end.scalarField(bodyFieldName);
    // The solver re-sorts the particles (reorderInterval); particleId is the index at the start.
    const auto& startIndex = end.scalarField(particleIdFieldName);
    const ScottRussellFall fall(0.21, 9.81, 1.03, 0.03);
    const double drop = fall.height(0.1) - 0.21; // eq (33) from Y = D
    std::size_t bodyParticles = 0;
    double highest = 0.0;
    for (std::size_t i = 0; i < end.size(); ++i) {
        if (id[i] == 1.0) {
            ++bodyParticles;
            const Vector<2> expected =
                start.positions()[static_cast<std::size_t>(startIndex[i])] + Vector<2>(0.0, drop);
            EXPECT_NEAR((end.positions()[i] - expected).norm(), 0.0, 1e-12) << i;
        } else if (end.kinds()[i] == ParticleKind::fluid) {
            highest = std::max(highest, end.positions()[i].y());
        }
    }
    EXPECT_GT(bodyParticles, 0u);
    // The box (bottom at D + drop, 0.3 m wide) holds no fluid: it pushed the water aside.
    EXPECT_EQ(fluidInside(end, {0.0, 0.21 + drop}, {0.3, 0.61 + drop}), 0u);
    // The displaced water rises beside the box: above the still-water lattice top (the last
    // row's centre at 0.195 m) by a good part of the 3.2 cm the box has sunk.
    EXPECT_GT(highest, 0.195 + 0.01) << "drop " << drop;
}

TEST(MovingBody, BoxAtConstantSpeedPushesWaterWithoutAnyParticleCrossing) {
    ScratchCase c(test::sourceDir() / "tutorials/scottRussellWaveGenerator");
    makeTinyScottRussell(c);
    c.edit("system/mpsSchemes.yaml", "particleSpacing: 0.03", "particleSpacing: 0.015");
    c.edit("system/controlDict.yaml", "endTime: 0.1 ", "endTime: 0.3 ");
    // A submerged 0.12 m square box towed to the right at 0.3 m/s through 0.21 m of water.
    c.edit("system/generateParticlesDict.yaml", "min: [0.0, 0.21]      # bottom on the still water",
           "min: [0.3, 0.045]");
    c.edit("system/generateParticlesDict.yaml", "max: [0.3, 0.61]", "max: [0.42, 0.165]");
    std::ofstream(c.dir() / "constant/dynamicMotion.yaml")
        << "bodies:\n  box:\n    motion: {type: constant, velocity: [0.3, 0]}\n";
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    for (double t : {0.05, 0.1, 0.15, 0.2, 0.25, 0.3}) {
        const auto set = c.at(t);
        const double dx = 0.3 * t;
        // No fluid centre inside the box's faces (the wall particles sit half a spacing inside).
        EXPECT_EQ(fluidInside(set, {0.3 + dx, 0.045}, {0.42 + dx, 0.165}), 0u) << t;
    }
    // The water ahead of the box moves with it.
    const auto set = c.at(0.3);
    double sum = 0.0;
    int count = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const auto& x = set.positions()[i];
        if (set.kinds()[i] == ParticleKind::fluid && x.x() > 0.51 && x.x() < 0.56 &&
            x.y() > 0.045 && x.y() < 0.165) {
            sum += set.velocities()[i].x();
            ++count;
        }
    }
    ASSERT_GT(count, 0);
    EXPECT_GT(sum / count, 0.1) << "mean x-velocity of the water just ahead of the box";
}

// With a moving body, the variational projection and a kernel whose pair force peaks beyond
// the collisions' reach (KF6: re/3 = 0.7 l0 at 2.1 l0), mpsFoam warns before it runs: that
// combination pushed fluid through the wall under the Scott Russell box (docs/stability.md,
// "A falling body with a smooth kernel and the variational pair"). Not for KF5, the standard
// projection or collisions at the peak.
TEST(MovingBody, VariationalProjectionWithASmoothKernelWarnsOfSqueezedFluid) {
    struct Setting {
        std::string kernel;
        std::string distance;
        bool variational;
        bool warns;
    };
    for (const auto& s :
         {Setting{"KF6", "0.5", true, true}, Setting{"KF6", "0.75", true, false},
          Setting{"KF5", "0.5", true, false}, Setting{"KF6", "0.5", false, false}}) {
        SCOPED_TRACE(s.kernel + ", collision distance " + s.distance +
                     (s.variational ? ", variational" : ", standard"));
        ScratchCase c(test::sourceDir() / "tutorials/scottRussellWaveGenerator");
        makeTinyScottRussell(c);
        c.edit("system/mpsSchemes.yaml", "kernel: KF5", "kernel: " + s.kernel);
        c.edit("system/mpsSchemes.yaml", "distance: 0.5,", "distance: " + s.distance + ",");
        if (s.variational) {
            c.edit("system/mpsSolution.yaml", "pressure:\n",
                   "pressure:\n  projection: variational\n");
        }
        c.generate();
        testing::internal::CaptureStderr();
        Log::setQuiet(true);
        Simulation<2>({c.dir(), true}).logSettings();
        Log::setQuiet(false);
        const std::string err = testing::internal::GetCapturedStderr();
        if (s.warns) {
            EXPECT_NE(err.find("pair force is largest at 0.70 l0"), std::string::npos) << err;
            EXPECT_NE(err.find("distance: 0.70}"), std::string::npos) << err;
            EXPECT_NE(err.find("A falling body with a smooth kernel"), std::string::npos) << err;
        } else {
            EXPECT_EQ(err.find("pair force"), std::string::npos) << err;
        }
    }
}
