#pragma once

#include "core/Application.hpp"
#include "functionObjects/FunctionObjectList.hpp"
#include "postProcessing/TimeSelection.hpp"

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mps {

//- What mpsPostProcess is asked to do besides the case options.
struct PostProcessOptions {
    std::string time;                   // -time: see TimeSelection ("" = every written time)
    bool latestTime = false;            // -latestTime
    std::vector<std::string> functions; // -func items: "name" or "name{yaml map}"
    bool overwrite = false;             // -overwrite: replace earlier output of the same name
};

//- Function objects run after the fact on written times (the solver's function objects,
//  docs/functionObjects.md "After the run"). The constructor reads and checks everything (the
//  dictionaries, the -func items, the time selection, the fields the objects need, and that no
//  earlier output would be replaced) and writes nothing; run() reads each selected time's
//  particles, runs the objects and flushes their tables.
//
//  Which objects: without -func, every enabled entry of system/functions.yaml. A -func item
//  "name" is that entry of the file or, if the file has none, the function object type of that
//  name with its defaults; "name{key: value, ...}" is a new entry given on the command line
//  (its `type` defaults to `name` when `name` is a type). Output goes, as in the solver, to
//  postProcessing/<name>/<first selected time>/.
template <int Dim>
class PostProcess {
public:
    PostProcess(const CaseOptions& caseOptions, const PostProcessOptions& options);

    void run();

    //- The times run() will visit (name, value), in order.
    const std::vector<std::pair<double, std::filesystem::path>>& times() const { return times_; }
    std::vector<std::string> functionNames() const { return functions_.names(); }

private:
    std::filesystem::path caseDir_;
    std::vector<std::pair<double, std::filesystem::path>> times_;
    FunctionObjectList<Dim> functions_;
    std::vector<Dictionary> dictionaries_;  // echoed to the log
    std::optional<ParticleSet<Dim>> first_; // the first time, read by the constructor's checks
    double firstFileTime_ = 0.0;
};

} // namespace mps
