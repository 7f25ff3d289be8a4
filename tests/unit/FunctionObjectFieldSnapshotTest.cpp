// Function object fieldSnapshot: the table (and picture) of a particle field at chosen times.

#include "IoTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "functionObjects/FieldSnapshot.hpp"

#include <gtest/gtest.h>

using namespace mps;
using mps::test::errorOf;
using mps::test::readText;
using mps::test::ScopedTempDir;

namespace {

std::unique_ptr<FieldSnapshot<2>> make(const ScopedTempDir& dir, const std::string& text) {
    FunctionObjectContext context;
    context.caseDir = dir.path();
    context.particleSpacing = 0.1;
    const auto dict = Dictionary::fromString(text, "system/functions.yaml");
    auto f = std::make_unique<FieldSnapshot<2>>("snap", dict, context);
    dict.checkUnknownKeys();
    return f;
}

ParticleSet<2> threeParticles() {
    ParticleSet<2> set;
    set.add(ParticleKind::fluid, {0.5, 0.25}, {3.0, 4.0}, 1250.0);
    set.add(ParticleKind::wall, {0.5, -0.05}, {0.0, 0.0}, 2500.0);
    set.add(ParticleKind::dummy, {0.5, -0.15}, {0.0, 0.0}, 9e9);
    set.addScalarField("nut", 0.0)[0] = 1e-4;
    return set;
}

} // namespace

TEST(FieldSnapshot, WritesTheRequestedTimesOnlyWithoutDummies) {
    const ScopedTempDir dir;
    auto f = make(dir, "times: [0.5]\nrange: [0, 3000]\n");
    const auto set = threeParticles();
    f->execute(set, 0.25);
    f->execute(set, 0.5);
    const auto folder = dir.path() / "postProcessing/snap/0";
    EXPECT_FALSE(std::filesystem::exists(folder / "0.25"));
    const auto text = readText(folder / "0.5/snap.csv");
    EXPECT_NE(text.find("x,y,pressure\n0.5,0.25,1250\n0.5,-0.05,2500\n"), std::string::npos)
        << text;
    EXPECT_EQ(text.find("9000000000"), std::string::npos) << "dummies are not drawn";
    EXPECT_NE(readText(folder / "0.5/snap.gp").find("set cbrange [0:3000]"), std::string::npos);
    if (std::system("command -v gnuplot > /dev/null 2>&1") == 0) {
        EXPECT_TRUE(std::filesystem::exists(folder / "0.5/snap.png"));
    }
}

TEST(FieldSnapshot, SpeedAndScalarFields) {
    const ScopedTempDir dir;
    const auto set = threeParticles();
    EXPECT_EQ(make(dir, "times: [1]\nfield: speed\n")->value(set, 0), 5.0);
    EXPECT_EQ(make(dir, "times: [1]\nfield: nut\n")->value(set, 0), 1e-4);
    const auto message = errorOf([&] { make(dir, "times: [1]\nfield: k\n")->value(set, 0); });
    EXPECT_NE(message.find("no field 'k' (fields: pressure, speed, nut)"), std::string::npos)
        << message;
}

TEST(FieldSnapshot, BadInputIsReported) {
    const ScopedTempDir dir;
    auto message = errorOf([&] { make(dir, "field: pressure\n"); });
    EXPECT_NE(message.find("give the `times`"), std::string::npos) << message;
    message = errorOf([&] { make(dir, "times: [1]\nrange: [5, 1]\n"); });
    EXPECT_NE(message.find("key 'range': expected [min, max] with max > min"), std::string::npos)
        << message;
}
