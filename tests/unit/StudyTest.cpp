// mpsStudy's pieces: the study dictionary, the sweep, editing a copy of a case, the run record
// and the Pareto front. The whole application is tested on a tiny case in tests/cases.

#include "IoTestSupport.hpp"
#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "studies/CaseEdit.hpp"
#include "studies/StudyDict.hpp"
#include "studies/StudyRecord.hpp"
#include "studies/Sweep.hpp"

#include <cmath>
#include <fstream>

using namespace mps;
using mps::test::errorOf;
using mps::test::ScopedTempDir;

namespace {

StudyDict readStudy(const std::string& text) {
    const auto dict = Dictionary::fromString(text, "system/studyDict.yaml");
    auto s = StudyDict::read(dict);
    dict.checkUnknownKeys();
    return s;
}

void writeFile(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

// A case with two dictionaries and the leftovers of a run.
void makeCase(const std::filesystem::path& dir) {
    writeFile(dir / "system/mpsSchemes.yaml",
              "# comment\nparticleSpacing: 0.01\nkernel: KF5\ncollision: {enabled: true, distance: "
              "0.5}\n");
    writeFile(dir / "constant/transportProperties.yaml", "rho: 1000\nnu: 1.0e-6\n");
    writeFile(dir / "0/particles.vtu", "x");
    writeFile(dir / "0.5/particles.vtu", "x");
    writeFile(dir / "postProcessing/a/0/a.csv", "x");
    writeFile(dir / "log.mpsFoam", "x");
    writeFile(dir / "particles.pvd", "x");
    writeFile(dir / "validation/data.csv", "x");
    writeFile(dir / "study/old/runs/r/system/x.yaml", "x");
}

} // namespace

// parallel takes 1 to 64 runs at a time, both ends included (1 was refused once).
TEST(StudyDict, ParallelTakesOneToSixtyFour) {
    const std::string base = "name: k\nparameters:\n  mpsSchemes.kernel: [KF1]\n";
    EXPECT_EQ(readStudy(base + "parallel: 1\n").parallel, 1);
    EXPECT_EQ(readStudy(base + "parallel: 64\n").parallel, 64);
    EXPECT_THROW(readStudy(base + "parallel: 0\n"), Error);
    EXPECT_THROW(readStudy(base + "parallel: 65\n"), Error);
}

TEST(StudyDict, ReadsWithDefaultsAndListsOfAnyYaml) {
    const auto s = readStudy("name: k\nparameters:\n  mpsSchemes.kernel: [KF1, KF5]\n"
                             "  mpsSolution.pressure.solver: [{type: PCG, maxIter: 50}, "
                             "{type: cholmod}]\n");
    EXPECT_EQ(s.name, "k");
    ASSERT_EQ(s.parameters.size(), 2u);
    EXPECT_EQ(s.parameters[0].values, (std::vector<std::string>{"KF1", "KF5"}));
    EXPECT_EQ(s.parameters[1].values,
              (std::vector<std::string>{"{type: PCG, maxIter: 50}", "{type: cholmod}"}));
    EXPECT_EQ(s.parallel, 2);
    EXPECT_EQ(s.commands, (std::vector<std::string>{"mpsGenerateParticles", "mpsFoam"}));
    EXPECT_TRUE(s.metrics.empty());
    EXPECT_TRUE(s.pareto.empty());
}

TEST(StudyDict, MetricsParetoAndOverrides) {
    auto s = readStudy("name: k\nparameters: {mpsSchemes.kernel: [KF1]}\nmetrics:\n"
                       "  err: {command: 'echo e=1', pattern: 'e=([0-9]+)'}\n"
                       "  rms: {command: 'echo r=2', pattern: 'r=([0-9]+)'}\npareto: rms\n");
    ASSERT_EQ(s.metrics.size(), 2u);
    EXPECT_EQ(s.pareto, "rms");
    s.override({"mpsSchemes.kernel=KF2,KF3", "controlDict.maxCo=0.1,0.2"});
    ASSERT_EQ(s.parameters.size(), 2u);
    EXPECT_EQ(s.parameters[0].values, (std::vector<std::string>{"KF2", "KF3"}));
    EXPECT_EQ(s.parameters[1].key, "controlDict.maxCo");
    // Values may be maps: commas inside braces or brackets do not split.
    s.override({"momentumTransport={model: inviscid},{model: kEpsilon, initialK: 1.0e-5}"});
    EXPECT_EQ(s.parameters.back().key, "momentumTransport"); // a whole dictionary
    EXPECT_EQ(
        s.parameters.back().values,
        (std::vector<std::string>{"{model: inviscid}", "{model: kEpsilon, initialK: 1.0e-5}"}));
    EXPECT_NE(errorOf([&] { s.override({"mpsSchemes.kernel="}); }).find("key=value"),
              std::string::npos);
    EXPECT_NE(errorOf([&] { s.override({"a.b={x: 1"}); }).find("unbalanced"), std::string::npos);
}

TEST(StudyDict, BadDictionariesNameTheKey) {
    const auto bad = [](const std::string& text) { return errorOf([&] { readStudy(text); }); };
    EXPECT_NE(bad("name: a/b\nparameters: {mpsSchemes.kernel: [KF1]}\n").find("key 'name'"),
              std::string::npos);
    EXPECT_NE(bad("name: a\nparameters: {mpsSchemes.kernel: []}\n").find("at least one value"),
              std::string::npos);
    EXPECT_NE(bad("name: a\nparameters: {}\n").find("at least one swept key"), std::string::npos);
    EXPECT_NE(bad("name: a\nparameters: {mpsSchemes.kernel: [KF1]}\nmetrics: {e: {command: x, "
                  "pattern: 'e=[0-9]+'}}\n")
                  .find("needs a group"),
              std::string::npos);
    EXPECT_NE(bad("name: a\nparameters: {mpsSchemes.kernel: [KF1]}\nmetrics: {e: {command: x, "
                  "pattern: 'e=([0-9]+)'}}\npareto: f\n")
                  .find("accepted values: e"),
              std::string::npos);
    EXPECT_NE(bad("name: a\nparameters: {mpsSchemes.kernel: [KF1]}\nparalel: 3\n")
                  .find("did you mean 'parallel'"),
              std::string::npos);
}

TEST(StudySweep, EveryCombinationFirstKeySlowestWithReadableNames) {
    const auto runs = expandSweep(
        {{"mpsSchemes.kernel", {"KF1", "KF5"}},
         {"mpsSolution.pressure.solver", {"{type: PCG, maxIter: 50}", "{type: cholmod}"}},
         {"controlDict.maxCo", {"0.1"}}});
    ASSERT_EQ(runs.size(), 4u);
    EXPECT_EQ(runs[0].name, "kernel-KF1_solver-PCG-50_maxCo-0.1");
    EXPECT_EQ(runs[1].name, "kernel-KF1_solver-cholmod_maxCo-0.1");
    EXPECT_EQ(runs[2].name, "kernel-KF5_solver-PCG-50_maxCo-0.1");
    EXPECT_EQ(runs[3].settings[0],
              (std::pair<std::string, std::string>{"mpsSchemes.kernel", "KF5"}));
    EXPECT_EQ(runs[3].settings[1].second, "{type: cholmod}");
    // Values that read the same in a folder name are an error, not a silent overwrite.
    EXPECT_NE(errorOf([] {
                  expandSweep({{"a.x", {"1/2", "1-2"}}});
              }).find("two runs would be named"),
              std::string::npos);
}

TEST(StudyCaseEdit, ResolvesChecksAndSetsKeysOfACopy) {
    ScopedTempDir dir;
    makeCase(dir.path());
    EXPECT_EQ(CaseKey::resolve(dir.path(), "transportProperties.nu").file,
              std::filesystem::path("constant/transportProperties.yaml"));
    EXPECT_EQ(CaseKey::resolve(dir.path(), "mpsSchemes.collision.distance").path,
              "collision.distance");
    EXPECT_NE(errorOf([&] { CaseKey::resolve(dir.path(), "mpsSolution.x"); })
                  .find("no system/mpsSolution.yaml nor constant/mpsSolution.yaml; its "
                        "dictionaries: mpsSchemes, transportProperties"),
              std::string::npos);
    EXPECT_NO_THROW(checkCaseKey(dir.path(), "mpsSchemes.collision.distance"));
    EXPECT_NE(errorOf([&] {
                  checkCaseKey(dir.path(), "mpsSchemes.kernal");
              }).find("has no key 'kernal'; keys there: particleSpacing, kernel, collision"),
              std::string::npos);
    EXPECT_NE(errorOf([&] {
                  checkCaseKey(dir.path(), "mpsSchemes.collision.dist");
              }).find("no key 'collision.dist'; keys there: enabled, distance"),
              std::string::npos);

    setCaseValue(dir.path(), "mpsSchemes.collision.distance", "0.8");
    setCaseValue(dir.path(), "mpsSchemes.kernel", "{type: KF1, alpha: 0.3}");
    const auto d = Dictionary::fromFile(dir / "system/mpsSchemes.yaml");
    EXPECT_EQ(d.get<double>("particleSpacing"), 0.01); // untouched
    EXPECT_EQ(d.subDict("collision").get<double>("distance"), 0.8);
    EXPECT_TRUE(d.subDict("collision").get<bool>("enabled"));
    EXPECT_EQ(d.subDict("kernel").get<std::string>("type"), "KF1");
    EXPECT_EQ(d.subDict("kernel").get<double>("alpha"), 0.3);
    EXPECT_NE(errorOf([&] {
                  setCaseValue(dir.path(), "mpsSchemes.kernel", "{a: [}");
              }).find("is not YAML"),
              std::string::npos);
}

TEST(StudyCaseEdit, CopyLeavesOutRunOutputAndTheStudy) {
    ScopedTempDir dir;
    makeCase(dir / "case");
    copyCaseForRun(dir / "case", dir / "run", dir / "case/study");
    const auto has = [&](const char* p) { return std::filesystem::exists(dir / "run" / p); };
    EXPECT_TRUE(has("system/mpsSchemes.yaml"));
    EXPECT_TRUE(has("constant/transportProperties.yaml"));
    EXPECT_TRUE(has("validation/data.csv"));
    EXPECT_TRUE(has("0/particles.vtu")); // the earliest time: a case may come without a generator
    EXPECT_FALSE(has("0.5"));
    EXPECT_FALSE(has("postProcessing"));
    EXPECT_FALSE(has("log.mpsFoam"));
    EXPECT_FALSE(has("particles.pvd"));
    EXPECT_FALSE(has("study"));
    EXPECT_THROW(copyCaseForRun(dir / "case", dir / "run", dir / "case/study"), Error);
}

TEST(StudyRecord, RoundTripAndSettingsMustMatch) {
    ScopedTempDir dir;
    StudyRecord r;
    r.run = {"kernel-KF1",
             {{"mpsSchemes.kernel", "KF1"}, {"mpsSolution.pressure.solver", "{type: cholmod}"}}};
    r.status = "failed";
    r.exitCode = 3;
    r.lastCommand = "mpsFoam";
    r.wallClock = 12.5;
    r.steps = 321;
    r.millisecondsPerStep = 0.1 + 0.2;
    r.metrics = {{"err", 0.125}, {"rms", StudyRecord::nan}};
    r.write(dir / "study.yaml");

    StudyRecord back;
    ASSERT_TRUE(StudyRecord::read(dir / "study.yaml", r.run, back));
    EXPECT_EQ(back.status, "failed");
    EXPECT_EQ(back.exitCode, 3);
    EXPECT_EQ(back.lastCommand, "mpsFoam");
    EXPECT_EQ(back.wallClock, 12.5);
    EXPECT_EQ(back.steps, 321);
    EXPECT_EQ(back.millisecondsPerStep, 0.1 + 0.2); // shortest round-trip text
    EXPECT_TRUE(std::isnan(back.successfulTime));
    EXPECT_EQ(back.metrics.at("err"), 0.125);
    EXPECT_TRUE(std::isnan(back.metrics.at("rms")));

    StudyRun other = r.run;
    other.settings[0].second = "KF2";
    EXPECT_FALSE(StudyRecord::read(dir / "study.yaml", other, back));
    other = r.run;
    other.settings.pop_back();
    EXPECT_FALSE(StudyRecord::read(dir / "study.yaml", other, back));
    EXPECT_FALSE(StudyRecord::read(dir / "none.yaml", r.run, back));
}

TEST(StudyRecord, ParetoFrontOfCompletedRuns) {
    const auto record = [](double time, double error, const char* status = "completed") {
        StudyRecord r;
        r.status = status;
        r.wallClock = time;
        r.metrics["e"] = error;
        return r;
    };
    // 0 and 2 trade speed for accuracy; 1 is slower and worse than 0; 3 ties 0 in time but is
    // worse; 4 is best of all but failed; 5 has no value; -0.05 counts as an error of 0.05.
    const std::vector<StudyRecord> records{record(1, 0.2),
                                           record(2, 0.3),
                                           record(4, -0.05),
                                           record(1, 0.25),
                                           record(0.5, 0.01, "failed"),
                                           record(3, StudyRecord::nan)};
    EXPECT_EQ(paretoFront(records, "e"), (std::vector<std::size_t>{0, 2}));
    EXPECT_TRUE(paretoFront(records, "other").empty());
}
