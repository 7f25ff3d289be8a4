// mpsStudy: run a case over a parameter sweep (system/studyDict.yaml and -set), each run in its
// own copy under study/<name>/runs/, a few at a time, and collect wall clock, time per step,
// successful simulation time and accuracy metrics into study/<name>/results.csv, results.md and
// the speed/accuracy plot pareto.png. Exit codes: 0 every run over (each run's own status is in
// the table), 1 bad input (nothing written), 130 interrupted (finished runs kept).

#include "core/Application.hpp"
#include "studies/Study.hpp"

#include <CLI/CLI.hpp>
#include <filesystem>

int main(int argc, char** argv) {
    mps::Application app("mpsStudy", "Run an mpsFoam case over a parameter sweep");
    mps::StudyOptions options;
    std::string dict = options.dict.string();
    auto& cli = app.cli();
    cli.add_option("--dict", dict, "Study dictionary, relative to the case")->capture_default_str();
    cli.add_option("--set", options.sets,
                   "Sweep key=v1,v2,... (repeatable; replaces or adds to the dictionary's), e.g. "
                   "mpsSchemes.kernel=KF1,KF5");
    cli.add_option("--parallel", options.parallel, "Runs at a time (default: the dictionary's)")
        ->check(CLI::Range(1, 64));
    // The applications next to this one, so a study runs the build it belongs to.
    options.applications = std::filesystem::canonical("/proc/self/exe").parent_path();
    int status = 0;
    const int code = app.run(argc, argv, [&](const mps::CaseOptions& caseOptions) {
        options.dict = dict;
        mps::Study study(caseOptions, options);
        if (!caseOptions.dryRun) {
            status = study.run();
        }
    });
    return code != 0 ? code : status;
}
