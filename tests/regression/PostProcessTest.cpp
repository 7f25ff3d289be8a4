// mpsPostProcess on a tiny solved dam break: the tables it writes after the run equal the rows
// the solver wrote during the run at the same times.

#include "postProcessing/PostProcess.hpp"

#include "ScratchCase.hpp"
#include "core/Error.hpp"

#include <map>

using namespace mps;
using mps::test::ScratchCase;

namespace {

// The data rows of a function object table, keyed by their time column (the first), as text.
std::map<std::string, std::string> rowsByTime(const std::string& table) {
    std::map<std::string, std::string> rows;
    std::istringstream in(table);
    bool header = false;
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#') {
            continue;
        }
        if (!header) {
            header = true;
            continue;
        }
        rows[line.substr(0, line.find(','))] = line;
    }
    return rows;
}

class PostProcessTest : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        solved_ = std::make_unique<ScratchCase>(test::sourceDir() / "tutorials/damBreak");
        solved_->edit("system/mpsSchemes.yaml", "particleSpacing: 0.0073",
                      "particleSpacing: 0.0146");
        solved_->edit("system/controlDict.yaml", "endTime: 1.0 ", "endTime: 0.1 ");
        solved_->edit("system/controlDict.yaml", "writeInterval: 0.05 ", "writeInterval: 0.05 ");
        solved_->generate();
        ASSERT_EQ(solved_->solve(), 0);
    }
    static void TearDownTestSuite() { solved_.reset(); }

    static void postProcess(PostProcessOptions options) {
        Log::setQuiet(true);
        PostProcess<2> run({solved_->dir(), false}, options);
        run.run();
        Log::setQuiet(false);
    }
    static std::string errorOf(PostProcessOptions options) {
        try {
            Log::setQuiet(true);
            PostProcess<2> run({solved_->dir(), false}, options);
        } catch (const Error& e) {
            Log::setQuiet(false);
            return e.what();
        }
        Log::setQuiet(false);
        return "";
    }

    static std::unique_ptr<ScratchCase> solved_;
};

std::unique_ptr<ScratchCase> PostProcessTest::solved_;

} // namespace

TEST_F(PostProcessTest, ReproducesTheSolversRowsAtWrittenTimes) {
    postProcess({"0.05:", false, {}, false});
    for (const std::string name : {"surgeFront", "freeSurface", "probes"}) {
        const auto during =
            rowsByTime(solved_->read("postProcessing/" + name + "/0/" + name + ".csv"));
        const auto after =
            rowsByTime(solved_->read("postProcessing/" + name + "/0.05/" + name + ".csv"));
        ASSERT_EQ(after.size(), 2u) << name;
        for (const auto& [time, row] : after) {
            ASSERT_TRUE(during.contains(time)) << name << " has no solver row at " << time;
            // Positions, velocities, pressure and flags are written in Float64 and read back bit
            // for bit, so the rows are the same text.
            EXPECT_EQ(row, during.at(time)) << name;
        }
    }
}

TEST_F(PostProcessTest, CommandLineFunctionObjectUnderItsOwnName) {
    postProcess({"", true, {"front2{type: surgeFront}"}, false});
    const auto after = rowsByTime(solved_->read("postProcessing/front2/0.1/front2.csv"));
    const auto during = rowsByTime(solved_->read("postProcessing/surgeFront/0/surgeFront.csv"));
    ASSERT_EQ(after.size(), 1u);
    EXPECT_EQ(after.begin()->second, during.at(after.begin()->first));
}

TEST_F(PostProcessTest, RefusesToReplaceOutputAndRejectsBadSelections) {
    // The solver's tables are under postProcessing/<name>/0/: a run from time 0 would replace them.
    EXPECT_NE(
        errorOf({"", false, {"surgeFront"}, false}).find("postProcessing/surgeFront/0 exists"),
        std::string::npos);
    EXPECT_NE(errorOf({"", false, {"nonsense"}, false}).find("valid types:"), std::string::npos);
    EXPECT_NE(errorOf({"5:6", false, {}, false}).find("matches no written time"),
              std::string::npos);
    // The generator's time 0 has no free-surface flags, which freeSurfaceCount needs.
    EXPECT_NE(errorOf({"0", false, {"fs0{type: freeSurfaceCount}"}, false})
                  .find("has no field 'freeSurface'"),
              std::string::npos);
    EXPECT_NE(errorOf({"", false, {"surgeFront{type: surgeFront}"}, false}).find("another name"),
              std::string::npos);
}
