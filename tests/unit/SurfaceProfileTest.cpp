// Free-surface extraction: surface points ordered into polylines (SurfacePolylines) and the
// freeSurface function object's files (summary, profile CSV, .vtp series).

#include "IoTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "functionObjects/FreeSurfaceProfile.hpp"
#include "functionObjects/SurfacePolylines.hpp"
#include "io/VtpPolylines.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace mps;
using mps::test::readText;
using mps::test::ScopedTempDir;

namespace {

constexpr double l0 = 0.01;

// The points in a random order (the result must not depend on it beyond ties), and the
// permutation to map the result back: shuffled[k] = points[original[k]].
std::vector<Vector<2>> shuffled(const std::vector<Vector<2>>& points,
                                std::vector<std::size_t>& original) {
    original.resize(points.size());
    for (std::size_t k = 0; k < points.size(); ++k) {
        original[k] = k;
    }
    std::mt19937 rng(7);
    std::shuffle(original.begin(), original.end(), rng);
    std::vector<Vector<2>> out;
    for (const auto k : original) {
        out.push_back(points[k]);
    }
    return out;
}

std::vector<std::size_t> inOriginalOrder(const SurfacePolylines::Polyline& line,
                                         const std::vector<std::size_t>& original) {
    std::vector<std::size_t> out;
    for (const auto k : line.points) {
        out.push_back(original[k]);
    }
    return out;
}

FunctionObjectContext contextIn(const ScopedTempDir& dir) {
    FunctionObjectContext context;
    context.caseDir = dir.path();
    context.particleSpacing = l0;
    return context;
}

} // namespace

TEST(SurfacePolylines, FlatSurfaceIsOneOpenLineFromItsLeftEnd) {
    std::vector<Vector<2>> line;
    for (int i = 0; i < 20; ++i) {
        line.emplace_back(i * l0, 0.3);
    }
    std::vector<std::size_t> original;
    const auto points = shuffled(line, original);
    const auto result = SurfacePolylines::order(points, 1.5 * l0, 3);
    ASSERT_EQ(result.lines.size(), 1u);
    EXPECT_FALSE(result.lines[0].closed);
    std::vector<std::size_t> expected(20);
    for (std::size_t k = 0; k < 20; ++k) {
        expected[k] = k;
    }
    EXPECT_EQ(inOriginalOrder(result.lines[0], original), expected);
    EXPECT_NEAR(result.length(points), 19 * l0, 1e-12);
    EXPECT_EQ(result.droplets, 0u);
}

TEST(SurfacePolylines, LongSlopedSurfaceIsOrderedWithoutASparseGridWarning) {
    // 2000 points along a diagonal: the neighbour search's bounding grid has ~3.6e6 cells for
    // them, so it is sparse, as a surface's always is at fine spacings. That is expected there,
    // not a sign of particles leaving the domain: nothing may be written to stderr.
    std::vector<Vector<2>> line;
    for (int i = 0; i < 2000; ++i) {
        line.emplace_back(i * l0 * std::numbers::sqrt2 / 2, i * l0 * std::numbers::sqrt2 / 2);
    }
    testing::internal::CaptureStderr();
    const auto result = SurfacePolylines::order(line, 1.5 * l0, 3);
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    ASSERT_EQ(result.lines.size(), 1u);
    EXPECT_EQ(result.lines[0].points.size(), 2000u);
    EXPECT_NEAR(result.length(line), 1999 * l0, 1e-9);
}

TEST(SurfacePolylines, CircleIsOneClosedRingInAngularOrder) {
    constexpr int n = 48;
    const double radius = n * l0 / (2.0 * std::numbers::pi); // chord just below l0
    std::vector<Vector<2>> ring;
    for (int k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * k / n;
        ring.emplace_back(0.2 + radius * std::cos(a), 0.1 + radius * std::sin(a));
    }
    std::vector<std::size_t> original;
    const auto points = shuffled(ring, original);
    const auto result = SurfacePolylines::order(points, 1.5 * l0, 3);
    ASSERT_EQ(result.lines.size(), 1u);
    EXPECT_TRUE(result.lines[0].closed);
    const auto order = inOriginalOrder(result.lines[0], original);
    ASSERT_EQ(order.size(), static_cast<std::size_t>(n));
    // Consecutive points (and last to first) are angular neighbours: one way round.
    const int step = (static_cast<int>(order[1]) - static_cast<int>(order[0]) + n) % n;
    ASSERT_TRUE(step == 1 || step == n - 1);
    for (int k = 0; k < n; ++k) {
        const int a = static_cast<int>(order[k]);
        const int b = static_cast<int>(order[(k + 1) % n]);
        EXPECT_EQ((b - a + n) % n, step) << "at " << k;
    }
    const double chord = 2.0 * radius * std::sin(std::numbers::pi / n);
    EXPECT_NEAR(result.length(points), n * chord, 1e-12);
}

TEST(SurfacePolylines, SeparateSurfacesDropletsAndBranches) {
    std::vector<Vector<2>> points;
    for (int i = 0; i < 10; ++i) {
        points.emplace_back(i * l0, 0.0); // surface A
    }
    for (int i = 0; i < 6; ++i) {
        points.emplace_back(0.5 + i * l0, 0.05); // surface B, far from A
    }
    points.emplace_back(0.3, 0.3); // a droplet of two
    points.emplace_back(0.3 + l0, 0.3);
    const auto result = SurfacePolylines::order(points, 1.5 * l0, 3);
    ASSERT_EQ(result.lines.size(), 2u);
    EXPECT_EQ(result.lines[0].points.size(), 10u);
    EXPECT_EQ(result.lines[1].points.size(), 6u);
    EXPECT_EQ(result.droplets, 1u);
    EXPECT_EQ(result.dropletPoints, 2u);
    // With minPoints 2 the pair is a line of its own.
    EXPECT_EQ(SurfacePolylines::order(points, 1.5 * l0, 2).lines.size(), 3u);

    // A jet rising from the middle of a flat surface: a branch. Every point ends up in exactly
    // one chain (or is a stray), and the first chain starts at an end of the surface.
    std::vector<Vector<2>> tee;
    for (int i = 0; i < 11; ++i) {
        tee.emplace_back(i * l0, 0.0);
    }
    for (int j = 1; j <= 5; ++j) {
        tee.emplace_back(5 * l0, j * l0);
    }
    const auto branched = SurfacePolylines::order(tee, 1.2 * l0, 3);
    ASSERT_GE(branched.lines.size(), 2u);
    std::vector<int> seen(tee.size(), 0);
    std::size_t total = branched.strays;
    for (const auto& line : branched.lines) {
        EXPECT_FALSE(line.closed);
        total += line.points.size();
        for (const auto k : line.points) {
            ++seen[k];
        }
    }
    EXPECT_EQ(total, tee.size());
    EXPECT_LE(*std::max_element(seen.begin(), seen.end()), 1);
    EXPECT_EQ(branched.lines[0].points.front(), 0u); // the left end, fewest links, smallest x
}

TEST(SurfacePolylines, EmptyInputAndBadLinkDistance) {
    EXPECT_TRUE(SurfacePolylines::order({}, l0, 3).lines.empty());
    const std::vector<Vector<2>> one{{0.0, 0.0}};
    EXPECT_THROW(SurfacePolylines::order(one, 0.0, 3), Error);
}

TEST(FreeSurfaceProfile, WritesSummaryProfilesAtTheIntervalAndTheVtpSeries) {
    ScopedTempDir dir;
    const FunctionObjectContext context = contextIn(dir);
    const auto dict = Dictionary::fromString("interval: 0.05\n", "functions.yaml");
    FreeSurfaceProfile profile("surface", dict, context);
    dict.checkUnknownKeys();

    // A 12 x 4 block whose top row is flagged, and a flagged wall particle (not fluid).
    ParticleSet<2> set;
    for (int j = 0; j < 4; ++j) {
        for (int i = 0; i < 12; ++i) {
            set.add(ParticleKind::fluid, Vector<2>((i + 0.5) * l0, (j + 0.5) * l0),
                    Vector<2>::Zero(), 0.0);
        }
    }
    set.add(ParticleKind::wall, Vector<2>(-0.5 * l0, 3.5 * l0), Vector<2>::Zero(), 0.0);
    auto& flag = set.addScalarField("freeSurface");
    for (std::size_t i = 36; i < set.size(); ++i) {
        flag[i] = 1.0;
    }
    for (const double t : {0.0, 0.01, 0.05, 0.07, 0.1}) {
        profile.execute(set, t);
    }
    profile.flush();

    const auto folder = dir.path() / "postProcessing/surface/0";
    const std::string summary = readText(folder / "surface.csv");
    EXPECT_NE(summary.find("time,lines,closedLines,points,droplets,dropletPoints,strays,length\n"
                           "0,1,0,12,0,0,0,0.11"),
              std::string::npos)
        << summary;
    EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 3 + 1 + 5);
    // Profiles at 0, 0.05 and 0.1 only.
    EXPECT_TRUE(std::filesystem::exists(folder / "0/surface.csv"));
    EXPECT_FALSE(std::filesystem::exists(folder / "0.01"));
    EXPECT_TRUE(std::filesystem::exists(folder / "0.05/surface.vtp"));
    EXPECT_FALSE(std::filesystem::exists(folder / "0.07"));
    EXPECT_TRUE(std::filesystem::exists(folder / "0.1/surface.vtp"));
    const std::string first = readText(folder / "0/surface.csv");
    EXPECT_NE(first.find("line,point,x,y,closed\n0,0,0.005,0.035,0\n0,1,0.015,0.035,0\n"),
              std::string::npos)
        << first;
    const std::string series = readText(folder / "surface.pvd");
    EXPECT_NE(series.find("file=\"0.05/surface.vtp\""), std::string::npos);
    // One entry per profile written: 0, 0.05 and 0.1.
    std::size_t entries = 0;
    for (auto at = series.find("<DataSet"); at != std::string::npos;
         at = series.find("<DataSet", at + 1)) {
        ++entries;
    }
    EXPECT_EQ(entries, 3u);

    double time = -1.0;
    const auto lines = readVtpPolylines(folder / "0.1/surface.vtp", &time);
    EXPECT_EQ(time, 0.1);
    ASSERT_EQ(lines.size(), 1u);
    EXPECT_FALSE(lines[0].closed);
    ASSERT_EQ(lines[0].points.size(), 12u);
    EXPECT_EQ(lines[0].points[11], Vector<3>(11.5 * l0, 3.5 * l0, 0.0));
}

TEST(VtpPolylines, ClosedAndOpenLinesRoundTrip) {
    ScopedTempDir dir;
    const std::vector<VtpPolyline> lines{
        {{{0.0, 0.0, 0.0}, {1.0, 0.0, 0.0}, {1.0, 1.0, 0.0}}, true},
        {{{2.0, 0.0, 0.5}, {3.0, 0.25, 0.5}}, false}};
    writeVtpPolylines(dir / "l.vtp", lines, 0.25);
    double time = 0.0;
    const auto back = readVtpPolylines(dir / "l.vtp", &time);
    EXPECT_EQ(time, 0.25);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_TRUE(back[0].closed);
    EXPECT_EQ(back[0].points, lines[0].points);
    EXPECT_FALSE(back[1].closed);
    EXPECT_EQ(back[1].points, lines[1].points);
    EXPECT_THROW(readVtpPolylines(dir / "none.vtp"), Error);
}

TEST(FreeSurfaceProfile, BadKeysAndMissingFlags) {
    ScopedTempDir dir;
    const FunctionObjectContext context = contextIn(dir);
    const auto bad = Dictionary::fromString("linkDistance: -1\n", "functions.yaml");
    EXPECT_THROW(FreeSurfaceProfile("s", bad, context), Error);
    const auto typo = Dictionary::fromString("intervall: 0.1\n", "functions.yaml");
    FreeSurfaceProfile ok("s", typo, context);
    EXPECT_THROW(typo.checkUnknownKeys(), Error);
    ParticleSet<2> noFlags;
    noFlags.add(ParticleKind::fluid, Vector<2>::Zero(), Vector<2>::Zero(), 0.0);
    EXPECT_THROW(ok.execute(noFlags, 0.0), Error);
}
