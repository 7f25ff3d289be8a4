// Plots of function object tables: columns found by name, references scaled and named, the
// gnuplot script and the PNG.

#include "functionObjects/CsvPlot.hpp"

#include "IoTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"

using namespace mps;
using mps::test::errorOf;
using mps::test::readText;
using mps::test::ScopedTempDir;
using mps::test::writeText;

namespace {

std::optional<CsvPlot> readPlot(const std::string& text, const std::filesystem::path& caseDir) {
    const auto dict = Dictionary::fromString(text, "functions.yaml");
    auto plot = CsvPlot::read(dict, caseDir, "front");
    dict.checkUnknownKeys();
    return plot;
}

} // namespace

TEST(CsvPlot, ScriptUsesColumnsByNameAndScaledNamedReferences) {
    ScopedTempDir dir;
    writeText(dir / "front.csv", "# what\n# time [s], front [m], height [m]\ntime,front,height\n"
                                 "0,0.146,0.292\n0.1,0.2,0.25\n");
    writeText(dir / "ref.csv", "# T, Z\nT,Z\n0,1\n1,1.5\n");
    const auto plot = readPlot("plot:\n  y: [front]\n  title: Front\n  references:\n"
                               "    - {file: ref.csv, x: T, y: Z, scaleX: 0.5, scaleY: 0.146, "
                               "title: Someone (1996)}\n",
                               dir.path());
    ASSERT_TRUE(plot.has_value());
    const auto reason = plot->draw(dir / "front.csv");
    EXPECT_FALSE(reason.has_value()) << *reason; // gnuplot comes with etc/install-dependencies
    const std::string script = readText(dir / "front.gp");
    // Three lines before the first row; x is column 1, front column 2; the reference's own
    // columns 1 and 2, scaled, with its legend.
    EXPECT_NE(script.find("'front.csv' skip 3 using 1:2 with lines linewidth 2 title 'front'"),
              std::string::npos)
        << script;
    EXPECT_EQ(script.find("using 1:3"), std::string::npos) << "height was not asked for";
    EXPECT_NE(script.find("skip 2 using (0.5*$1):(0.146*$2) with points pointtype 7 "
                          "title 'Someone (1996)'"),
              std::string::npos)
        << script;
    const std::string png = readText(dir / "front.png");
    ASSERT_GT(png.size(), 8u);
    EXPECT_EQ(png.substr(1, 3), "PNG");
}

TEST(CsvPlot, DefaultsNoPlotKeyAndReasons) {
    ScopedTempDir dir;
    const auto none = Dictionary::fromString("other: 1\n", "f");
    EXPECT_FALSE(CsvPlot::read(none, dir.path(), "x").has_value());
    const auto plot = readPlot("plot: {}\n", dir.path());
    ASSERT_TRUE(plot.has_value());
    EXPECT_EQ(plot->title, "front");
    EXPECT_EQ(*plot->draw(dir / "missing.csv"), "no table yet");
    writeText(dir / "empty.csv", "# nothing yet\ntime,front\n");
    EXPECT_EQ(*plot->draw(dir / "empty.csv"), "no rows yet");
    // Every column but x by default.
    writeText(dir / "t.csv", "time,a,b\n0,1,2\n");
    EXPECT_FALSE(plot->draw(dir / "t.csv").has_value());
    const std::string script = readText(dir / "t.gp");
    EXPECT_NE(script.find("using 1:2"), std::string::npos);
    EXPECT_NE(script.find("using 1:3"), std::string::npos);
}

TEST(CsvPlot, BadColumnsFilesAndTitles) {
    ScopedTempDir dir;
    writeText(dir / "ref.csv", "T,Z\n0,1\n");
    writeText(dir / "t.csv", "time,front\n0,1\n");
    const auto plot = readPlot("plot: {y: [fronts]}\n", dir.path());
    EXPECT_NE(
        errorOf([&] {
            plot->draw(dir / "t.csv");
        }).find("no column 'fronts' in " + (dir / "t.csv").string() + "; its columns: time, front"),
        std::string::npos);
    EXPECT_NE(errorOf([&] {
                  readPlot("plot: {references: [{file: nope.csv, x: T, y: Z, title: A}]}\n",
                           dir.path());
              }).find("no file nope.csv"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  readPlot("plot: {references: [{file: ref.csv, x: T, y: Z, title: ' '}]}\n",
                           dir.path());
              }).find("name the reference's source"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  readPlot("plot: {references: [{file: ref.csv, x: T, y: Z}]}\n", dir.path());
              }).find("title"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  readPlot("plot: {colour: red}\n", dir.path());
              }).find("unknown key 'plot.colour'"),
              std::string::npos);
    const auto badRef =
        readPlot("plot: {references: [{file: ref.csv, x: T, y: W, title: A}]}\n", dir.path());
    EXPECT_NE(errorOf([&] { badRef->draw(dir / "t.csv"); }).find("no column 'W'"),
              std::string::npos);
}
