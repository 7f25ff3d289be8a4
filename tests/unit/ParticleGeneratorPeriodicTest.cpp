// The generator's periodic tank (`tank.periodic`): the lattice spans the period in whole
// spacings, walls and dummies only at the ends of the other axes, complete neighbourhoods across
// the seam; and the bad periods refused at their key.

#include "case/MpsSchemes.hpp"
#include "case/TankPeriodicity.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "core/Log.hpp"
#include "generation/NumberDensityReport.hpp"
#include "generation/ParticleGenerator.hpp"
#include "particles/TransportProperties.hpp"

#include <cmath>
#include <gtest/gtest.h>
#include <set>
#include <string>

using namespace mps;

namespace {

const std::string radii = "{numberDensity: 2.1, gradient: 2.1, laplacian: 3.1}";

MpsSchemes<2> schemes() {
    return MpsSchemes<2>::read(Dictionary::fromString(
        "particleSpacing: 0.1\nkernel: KF5\neffectiveRadius: " + radii + "\n",
        "system/mpsSchemes.yaml"));
}

TransportProperties<2> transport() {
    return TransportProperties<2>::read(
        Dictionary::fromString("rho: 1000\ng: [1, 0]\n", "constant/transportProperties.yaml"));
}

// A channel 1.0 long (10 spacings, periodic) and 0.6 high between a floor and a lid.
std::string channel(const std::string& tankExtra, const std::string& max = "[1.0, 0.6]") {
    return "tank: {min: [0, 0], max: " + max + ", openTop: false" + tankExtra +
           "}\nfluid:\n  - {min: [0, 0], max: " + max + ", pressure: zero}\n";
}

//- A generator of a generateParticlesDict text, with the schemes, transport and dictionary it
//  refers to.
struct Generator {
    explicit Generator(const std::string& text)
        : dict(Dictionary::fromString(text, "system/generateParticlesDict.yaml")),
          generator(dict, s, t) {}
    MpsSchemes<2> s = schemes();
    TransportProperties<2> t = transport();
    Dictionary dict;
    ParticleGenerator<2> generator;
};

//- The generator's error for a dictionary text, "" when it accepts it.
std::string errorOf(const std::string& text) {
    try {
        const Generator g(text);
        g.dict.checkUnknownKeys();
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(ParticleGeneratorPeriodic, WallsOnlyAtTheEndsOfTheOtherAxis) {
    Log::setQuiet(true);
    const Generator g(channel(", periodic: [x]"));
    g.dict.checkUnknownKeys();
    const auto set = g.generator.generate();
    Log::setQuiet(false);

    const auto& p = g.generator.tank().periodicity;
    ASSERT_TRUE(p.along(0));
    EXPECT_FALSE(p.along(1));
    EXPECT_EQ(p.lower[0], 0.0);
    EXPECT_DOUBLE_EQ(p.length[0], 1.0); // 10 whole spacings
    // 10 x 6 fluid; 2 wall and 3 dummy layers below and above, 10 columns each, nothing at x ends.
    EXPECT_EQ(set.count(ParticleKind::fluid), 60u);
    EXPECT_EQ(set.count(ParticleKind::wall), 2u * 2u * 10u);
    EXPECT_EQ(set.count(ParticleKind::dummy), 2u * 3u * 10u);
    std::set<long> columns;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const double x = set.positions()[i][0];
        EXPECT_GT(x, 0.0);
        EXPECT_LT(x, 1.0);
        columns.insert(std::lround(x / 0.1 - 0.5));
    }
    EXPECT_EQ(columns.size(), 10u); // the lattice columns 0 .. 9 and no other

    // Every wall particle has a complete neighbourhood across the seam too.
    const auto report = checkWallCompleteness(g.generator, g.s, 0.97);
    EXPECT_NEAR(report.minRatio, 1.0, 1e-12);
    EXPECT_EQ(report.belowBeta, 0u);
    // The same tank without `periodic` has side walls too: the option is what removed them.
    Log::setQuiet(true);
    const auto closed = Generator(channel("")).generator.generate();
    Log::setQuiet(false);
    EXPECT_GT(closed.count(ParticleKind::wall), set.count(ParticleKind::wall));
}

TEST(ParticleGeneratorPeriodic, NumberDensityIsUniformAlongTheChannel) {
    Log::setQuiet(true);
    const Generator g(channel(", periodic: [x]"));
    auto set = g.generator.generate();
    fillNumberDensity(set, g.s, g.generator.tank().periodicity);
    Log::setQuiet(false);
    // Fluid, walls and the inner dummies all see a full lattice: n is the same for every particle
    // of a row (the seam columns 0 and 9 included), and n0 for the fluid (full channel).
    const double n0 = set.numberDensity()[0];
    for (std::size_t i = 0; i < set.size(); ++i) {
        if (set.kinds()[i] == ParticleKind::fluid) {
            EXPECT_NEAR(set.numberDensity()[i], n0, 1e-12 * n0) << "particle " << i;
        }
    }
}

TEST(ParticleGeneratorPeriodic, BadPeriodsAreReportedAtTheirKey) {
    // 1.05 is 10.5 spacings: the lattice would not continue across the seam.
    const auto notWhole = errorOf(channel(", periodic: [x]", "[1.05, 0.6]"));
    EXPECT_NE(notWhole.find("system/generateParticlesDict.yaml:1:"), std::string::npos) << notWhole;
    EXPECT_NE(notWhole.find("key 'tank.periodic'"), std::string::npos) << notWhole;
    EXPECT_NE(notWhole.find("10.5 particle spacings"), std::string::npos) << notWhole;
    // 0.6 against 2 x 3.1 spacings = 0.62.
    const auto tooShort = errorOf(channel(", periodic: [x]", "[0.6, 0.6]"));
    EXPECT_NE(tooShort.find("shorter than two of the largest effective radius"), std::string::npos)
        << tooShort;
    EXPECT_EQ(errorOf(channel(", periodic: [x]", "[0.7, 0.6]")), ""); // 7 spacings: enough
    // 0.6 high against 2 x 3.1 spacings: the vertical axis is checked as the others.
    EXPECT_NE(errorOf(channel(", periodic: [y]")).find("the period along y"), std::string::npos);
    EXPECT_NE(errorOf(channel(", periodic: [x, x]")).find("listed twice"), std::string::npos);
    EXPECT_NE(errorOf(channel(", periodic: [z]")).find("unknown axis 'z'"), std::string::npos);
    EXPECT_NE(errorOf(channel(", periodic: x")).find("periodic"), std::string::npos);
    // An empty list is no periodic axis.
    EXPECT_EQ(errorOf(channel(", periodic: []")), "");
}

TEST(ParticleGeneratorPeriodic, ABoxPeriodicBothWaysHasNoWallsAndAFullLatticeEverywhere) {
    // The Taylor-Green tutorial's domain: 1.0 x 1.0, periodic along x and y.
    const std::string box = "tank: {min: [0, 0], max: [1.0, 1.0], periodic: [x, y]}\n"
                            "fluid:\n  - {min: [0, 0], max: [1.0, 1.0], pressure: zero, "
                            "taylorGreen: {velocity: 2.0, wavelength: 1.0}}\n";
    Log::setQuiet(true);
    const Generator g(box);
    g.dict.checkUnknownKeys();
    auto set = g.generator.generate();
    fillNumberDensity(set, g.s, g.generator.tank().periodicity);
    Log::setQuiet(false);
    ASSERT_EQ(set.size(), 100u);
    EXPECT_EQ(set.count(ParticleKind::fluid), 100u);
    const double n0 = set.numberDensity()[0];
    const TaylorGreenVortex vortex(2.0, 1.0);
    for (std::size_t i = 0; i < set.size(); ++i) {
        EXPECT_NEAR(set.numberDensity()[i], n0, 1e-12 * n0) << "particle " << i;
        const auto& x = set.positions()[i];
        const Vector<2> u = vortex.velocity<2>(x, 0.0, 0.0);
        EXPECT_EQ(set.velocities()[i], u) << "particle " << i;
        EXPECT_DOUBLE_EQ(set.pressure()[i], vortex.pressure<2>(x, 0.0, 0.0, 1000.0));
    }
    // u = -U cos(kx) sin(ky) at the lattice site (0.05, 0.25): -2 cos(pi/10) sin(pi/2).
    EXPECT_NEAR(set.velocities()[20][0], -2.0 * std::cos(0.1 * M_PI), 1e-14);
    // A periodic vertical axis has no top: openTop: true contradicts it, at its key.
    const auto open = errorOf("tank: {min: [0, 0], max: [1.0, 1.0], periodic: [x, y], "
                              "openTop: true}\nfluid:\n  - {min: [0, 0], max: [1.0, 1.0]}\n");
    EXPECT_NE(open.find("key 'tank.openTop'"), std::string::npos) << open;
}

TEST(ParticleGeneratorPeriodic, TheSolverReadsThePeriodFromTheSameKey) {
    const auto tank = Dictionary::fromString("min: [0, 0]\nmax: [1.0, 0.6]\nperiodic: [x]\n",
                                             "system/generateParticlesDict.yaml");
    const auto p = readTankPeriodicity<2>(tank, 0.1, 0.31);
    EXPECT_TRUE(p.along(0));
    EXPECT_DOUBLE_EQ(p.length[0], 1.0);
    // No key: not periodic, and min/max are not needed.
    const auto none = readTankPeriodicity<2>(
        Dictionary::fromString("wallLayers: 2\n", "system/generateParticlesDict.yaml"), 0.1, 0.31);
    EXPECT_FALSE(none.any());
}
