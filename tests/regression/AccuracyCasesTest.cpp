// The short versions of two accuracy cases of the stabilised-MPS issue, pinned to what the code
// computes today (neither meets its target; docs/validation-still-water.md, "The square lattice
// over 10 s", and docs/validation-runup.md, "Ten depths on a flat bed"). The bands hold the
// figures as the numerics stand and trip when a change moves them by a fifth or more.

#include "ScratchCase.hpp"

#include <algorithm>
#include <string>

using namespace mps;
using mps::test::csvRows;
using mps::test::ScratchCase;

TEST(AccuracyCases, StillTankOnTheSquareLatticeMovesAsMeasured) {
    // tests/cases/stillTankSquare to 2 s: from 1 s on the largest speed is 0.278 sqrt(gH) and
    // the mean RMS pressure error 11.3% of rho g H (targets 0.005 and 1%).
    ScratchCase c(test::sourceDir() / "tests/cases/stillTankSquare");
    c.edit("system/controlDict.yaml", "endTime: 10.0", "endTime: 2.0");
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    double fastest = 0.0, rms = 0.0;
    int count = 0;
    for (const auto& row : csvRows(c.read("postProcessing/still/0/still.csv"))) {
        ASSERT_EQ(row.size(), 6u);
        if (row[0] >= 1.0) { // time, maxSpeed, speedRatio, bottomError, rmsError, profileRms
            fastest = std::max(fastest, row[2]);
            rms += row[4];
            ++count;
        }
    }
    ASSERT_GT(count, 90);
    EXPECT_NEAR(fastest, 0.278, 0.05);
    EXPECT_NEAR(rms / count, 0.113, 0.02);
}

TEST(AccuracyCases, FlatBedSolitaryWaveKeepsItsMeasuredHeight) {
    // tests/cases/flatBedSolitary to 0.3 s: the crest from 0.6997 m to 1.0220 m, the fitted
    // height from 0.02050 to 0.01922 m (93.8%; 87.9% after 10 D, the target 97%).
    ScratchCase c(test::sourceDir() / "tests/cases/flatBedSolitary");
    c.edit("system/controlDict.yaml", "endTime: 1.0 ", "endTime: 0.3 ");
    c.generate();
    ASSERT_EQ(c.solve(), 0);
    const auto rows = csvRows(c.read("postProcessing/wave/0/wave.csv"));
    ASSERT_GT(rows.size(), 100u);
    const auto& first = rows.front(); // time, amplitude, crest, lengthScale, ...
    const auto& last = rows.back();
    EXPECT_NEAR(last[0], 0.3, 0.002);
    EXPECT_NEAR(last[1] / first[1], 0.938, 0.012);
    EXPECT_NEAR(last[2] - first[2], 0.3222, 0.01);
}
