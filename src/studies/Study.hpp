#pragma once

#include "core/Application.hpp"
#include "studies/StudyDict.hpp"
#include "studies/StudyRecord.hpp"

#include <filesystem>
#include <string>
#include <vector>

namespace mps {

//- What mpsStudy is asked besides the case options.
struct StudyOptions {
    std::filesystem::path dict = "system/studyDict.yaml"; // relative to the case
    std::vector<std::string> sets;                        // -set key=v1,v2 (override/add sweeps)
    int parallel = 0;                                     // -parallel N (0: the dictionary's)
    std::filesystem::path applications;                   // where mps applications are
};

//- A parameter sweep of a case (docs/studies.md). The constructor reads and checks the study
//  dictionary, every swept key against the case's dictionaries and the commands, and writes
//  nothing. run() makes a copy of the case per combination under study/<name>/runs/<run>/,
//  sets the swept values there, runs the commands in each copy (`parallel` runs at a time),
//  measures the metrics, and writes study/<name>/results.csv, results.md and pareto.png
//  (speed against accuracy, Pareto front marked). A run with a record (study.yaml) made with
//  the same settings is not run again; SIGINT/SIGTERM stop the running copies (they write their
//  state) and keep every finished run.
class Study {
public:
    Study(const CaseOptions& caseOptions, const StudyOptions& options);

    //- Returns 0 (all runs over, whatever their status) or 130 (interrupted).
    int run();

    const std::vector<StudyRun>& runs() const { return runs_; }
    const std::filesystem::path& outputDir() const { return outputDir_; }
    const std::vector<StudyRecord>& records() const { return records_; }

private:
    struct Active; // a run whose commands are executing
    std::string commandLine(const std::string& command) const;
    void finish(Active& active, int exitCode);
    void writeTables() const;
    void plotPareto() const;

    std::filesystem::path caseDir_;
    StudyDict dict_;
    std::filesystem::path applications_;
    std::filesystem::path outputDir_;
    std::vector<StudyRun> runs_;
    std::vector<StudyRecord> records_; // finished runs, in sweep order once run() returns
    std::string invocation_;
};

} // namespace mps
