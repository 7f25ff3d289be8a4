#include "PressureTestSupport.hpp"
#include "core/Error.hpp"
#include "operators/ReferenceDensity.hpp"
#include "pressure/FreeSurfaceCriterion.hpp"
#include "pressure/NumberDensitySurface.hpp"

#include <algorithm>
#include <cstdint>
#include <gtest/gtest.h>
#include <string>
#include <vector>

using namespace mps;

namespace {

std::unique_ptr<FreeSurfaceCriterion<2>> criterionFrom(const std::string& text) {
    const auto dict = Dictionary::fromString(text, "system/mpsSchemes.yaml");
    auto criterion = FreeSurfaceCriterion<2>::New(dict);
    dict.checkUnknownKeys();
    return criterion;
}

double betaOf(const FreeSurfaceCriterion<2>& c) {
    return dynamic_cast<const NumberDensitySurface<2>&>(c).beta();
}

std::string errorOf(const std::string& text) {
    try {
        criterionFrom(text);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

TEST(FreeSurface, HalfPlaneFlagsTheTopRowOnly) {
    // 21 columns x 10 rows at re_n = 2.1 l0. Away from the side and bottom edges (3 sites in;
    // the lattice has those edges too, and they are flagged), the top
    // row has n = (n0 + 2w(l0) + 2w(2l0))/2 < 0.97 n0 and the second row n0 - w(2l0) > 0.97 n0
    // for every kernel (docs/numerics-operators.md, "Number density"), so only the top row is
    // flagged.
    for (const std::string kernel : {"KF5", "KF6", "KF3"}) {
        const auto schemes = test::schemes2(kernel);
        auto set = test::latticeSet(21, 10, [](int, int) { return ParticleKind::fluid; });
        const auto list = test::neighbourList(set, schemes.reLargest());
        test::updateNumberDensity(set, list, schemes);
        std::vector<std::uint8_t> surface(set.size(), 7);
        criterionFrom("")->mark(set, test::pairsOf(list, schemes), surface);
        for (int j = 3; j < 10; ++j) {
            for (int i = 3; i < 18; ++i) {
                EXPECT_EQ(surface[static_cast<std::size_t>(j * 21 + i)], j == 9 ? 1 : 0)
                    << kernel << " site " << i << ", " << j;
            }
        }
        // The side edges are free surfaces too.
        EXPECT_EQ(surface[0 * 21 + 0], 1) << kernel;
        EXPECT_EQ(surface[3 * 21 + 20], 1) << kernel;
    }
}

TEST(FreeSurface, NoneFlagsNothingWhereNumberDensityWouldFlagTheEdges) {
    // The half plane of the test above: its top row and side edges are below beta n0, and
    // `none` (a fluid that fills its domain) flags none of them.
    const auto schemes = test::schemes2("KF5");
    auto set = test::latticeSet(21, 10, [](int, int) { return ParticleKind::fluid; });
    const auto list = test::neighbourList(set, schemes.reLargest());
    test::updateNumberDensity(set, list, schemes);
    std::vector<std::uint8_t> surface(set.size(), 7);
    const auto none = criterionFrom("freeSurface: none\n");
    EXPECT_EQ(none->name(), "none");
    none->mark(set, test::pairsOf(list, schemes), surface);
    EXPECT_EQ(std::count(surface.begin(), surface.end(), std::uint8_t{0}),
              static_cast<long>(surface.size()));
    EXPECT_EQ(criterionFrom("freeSurface: {criterion: none}\n")->name(), "none");
    // It has no coefficients: beta is an unknown key.
    EXPECT_NE(errorOf("freeSurface: {criterion: none, beta: 0.9}\n").find("beta"),
              std::string::npos);
}

TEST(FreeSurface, DummiesNeverAndExposedWallsAlways) {
    // An open tank filled to 6 of 10 rows: the wall columns above the water see air on one side
    // (exposed, flagged: they become Dirichlet), the walls below the water are complete. The
    // outer dummy layers have very low n and are still never flagged.
    const auto schemes = test::schemes2();
    auto set = test::tank(12, 10, 6);
    const auto list = test::neighbourList(set, schemes.reLargest());
    test::updateNumberDensity(set, list, schemes);
    const double n0 =
        referenceDensity<2>(*schemes.kernel, schemes.reNumberDensity(), test::spacing).n0;
    std::vector<std::uint8_t> surface(set.size());
    criterionFrom("freeSurface: numberDensity\n")->mark(set, test::pairsOf(list, schemes), surface);
    const double yWater = 0.41 + test::spacing * (5 + 6); // lower face of the first dry row
    std::size_t lowDummies = 0, exposedWalls = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
        const auto kind = set.kinds()[i];
        const double y = set.positions()[i].y();
        if (kind == ParticleKind::dummy) {
            EXPECT_EQ(surface[i], 0) << i;
            lowDummies += set.numberDensity()[i] < 0.97 * n0;
        } else if (kind == ParticleKind::wall && y > yWater + 2.1 * test::spacing) {
            // Out of reach of the water: the inner wall column sees air on its inner side.
            const double x = set.positions()[i].x();
            const bool innerColumn = std::abs(x - (0.23 + test::spacing * 4.5)) < 1e-9 ||
                                     std::abs(x - (0.23 + test::spacing * (5 + 12 + 0.5))) < 1e-9;
            if (innerColumn) {
                EXPECT_EQ(surface[i], 1) << i;
                ++exposedWalls;
            }
        } else if (kind == ParticleKind::wall && y < yWater - 2.1 * test::spacing) {
            EXPECT_EQ(surface[i], 0) << i; // covered by water and dummies
        }
    }
    EXPECT_GT(lowDummies, 10u);
    EXPECT_GT(exposedWalls, 0u);
}

TEST(FreeSurface, DictionaryFormsAndDefaults) {
    EXPECT_EQ(criterionFrom("")->name(), "numberDensity");
    EXPECT_DOUBLE_EQ(betaOf(*criterionFrom("")), 0.97);
    EXPECT_DOUBLE_EQ(betaOf(*criterionFrom("freeSurface: numberDensity\n")), 0.97);
    EXPECT_DOUBLE_EQ(
        betaOf(*criterionFrom("freeSurface: {criterion: numberDensity, beta: 0.95}\n")), 0.95);
    EXPECT_DOUBLE_EQ(betaOf(*criterionFrom("freeSurface: {beta: 0.9}\n")), 0.9);
    // Defaults are echoed with the rest of the file.
    const auto dict = Dictionary::fromString("", "system/mpsSchemes.yaml");
    FreeSurfaceCriterion<3>::New(dict);
    const auto echo = dict.echo();
    EXPECT_NE(std::find(echo.begin(), echo.end(), "freeSurface.beta: 0.97 (default)"), echo.end());
}

TEST(FreeSurface, BetaMustBeInsideZeroOne) {
    for (const std::string beta : {"1.0", "0", "-0.1", "1.5"}) {
        const auto message =
            errorOf("freeSurface: {criterion: numberDensity, beta: " + beta + "}\n");
        EXPECT_NE(message.find("beta"), std::string::npos) << beta << ": " << message;
        EXPECT_NE(message.find("(0, 1)"), std::string::npos) << beta << ": " << message;
    }
    EXPECT_THROW(NumberDensitySurface<2>(1.0), Error);
    EXPECT_THROW(NumberDensitySurface<2>(0.0), Error);
    EXPECT_NO_THROW(NumberDensitySurface<2>(0.5));
}

TEST(FreeSurface, UnknownCriterionAndCoefficient) {
    const auto message = errorOf("freeSurface: {criterion: neighbourCount}\n");
    EXPECT_NE(message.find("unknown free-surface criterion 'neighbourCount'"), std::string::npos)
        << message;
    EXPECT_NE(message.find("numberDensity"), std::string::npos) << message;
    EXPECT_NE(errorOf("freeSurface: {beta: 0.97, betta: 0.9}\n").find("unknown key"),
              std::string::npos);
    EXPECT_NE(errorOf("freeSurface: nonsense\n").find("nonsense"), std::string::npos);
}

TEST(FreeSurface, RejectsWrongSizes) {
    const auto schemes = test::schemes2();
    auto set = test::latticeSet(4, 4, [](int, int) { return ParticleKind::fluid; });
    const auto list = test::neighbourList(set, schemes.reLargest());
    std::vector<std::uint8_t> shortFlags(3);
    const NumberDensitySurface<2> criterion;
    EXPECT_THROW(criterion.mark(set, test::pairsOf(list, schemes), shortFlags), Error);
}
