#include "studies/SweptValues.hpp"

#include "core/Error.hpp"
#include "studies/CaseEdit.hpp"
#include "studies/Shell.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fmt/core.h>
#include <regex>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;

namespace mps {

namespace {

// A new folder under the system's temporary directory, removed with its contents at scope exit.
class TemporaryFolder {
public:
    TemporaryFolder() {
        std::string pattern = (fs::temp_directory_path() / "mpsStudy-check-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            throw Error(fmt::format("cannot make a temporary folder to check the swept values "
                                    "({}): {}",
                                    pattern, std::strerror(errno)));
        }
        path_ = pattern;
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    ~TemporaryFolder() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

struct CheckStep {
    std::string app;
    std::string command; // for /bin/sh, run in the copy
};

// The mps commands up to the solver: before it for real, the solver with -dry-run.
std::vector<CheckStep> checkSteps(const fs::path& applications,
                                  const std::vector<std::string>& commands) {
    bool hasSolver = false;
    for (const auto& command : commands) {
        hasSolver = hasSolver || firstWord(command) == "mpsFoam";
    }
    std::vector<CheckStep> steps;
    for (const auto& command : commands) {
        const std::string app = firstWord(command);
        if (!app.starts_with("mps")) {
            continue;
        }
        const std::string rest = afterFirstWord(command);
        const bool dryRun = !hasSolver || app == "mpsFoam";
        steps.push_back({app, shellQuoted((applications / app).string()) + " -case ." + rest +
                                  (dryRun ? " -dry-run" : "")});
        if (app == "mpsFoam") {
            break;
        }
    }
    return steps;
}

// The application's error lines, without its name and the closing "stopped" line; locations in
// the dictionary the sweep rewrote are dropped (its lines are the emitter's, not the user's).
std::string errorText(const std::string& output, const std::string& editedFile) {
    // "system/mpsSchemes.yaml:12:3" -> "system/mpsSchemes.yaml" (the file name taken literally)
    const std::regex location(
        std::regex_replace(editedFile, std::regex(R"([^A-Za-z0-9_/])"), R"(\$&)") +
        ":[0-9]+(:[0-9]+)?");
    std::istringstream in(output);
    std::string line;
    std::string text;
    while (std::getline(in, line)) {
        const auto at = line.find(": error: ");
        if (at == std::string::npos) {
            continue;
        }
        std::string message = line.substr(at + 9);
        if (message.starts_with("stopped; nothing more was written")) {
            continue;
        }
        message = std::regex_replace(message, location, editedFile);
        text += (text.empty() ? "" : "\n  ") + message;
    }
    if (text.empty()) {
        // not an error the application reported (a crash): its last line says what it can
        const auto last = output.find_last_not_of('\n');
        const auto start = last == std::string::npos ? 0 : output.rfind('\n', last);
        text = output.substr(start == std::string::npos ? 0 : start + 1);
    }
    return text;
}

} // namespace

std::optional<RefusedValue> findRefusedValue(const fs::path& caseDir, const fs::path& applications,
                                             const StudyDict& study) {
    const auto steps = checkSteps(applications, study.commands);
    if (steps.empty()) {
        return std::nullopt;
    }
    const TemporaryFolder scratch;
    for (std::size_t p = 0; p < study.parameters.size(); ++p) {
        const auto& parameter = study.parameters[p];
        const std::string editedFile = CaseKey::resolve(caseDir, parameter.key).file.string();
        for (std::size_t v = 0; v < parameter.values.size(); ++v) {
            const fs::path copy = scratch.path() / fmt::format("p{}v{}", p, v);
            copyCaseForRun(caseDir, copy, caseDir / "study");
            setCaseValue(copy, parameter.key, parameter.values[v]);
            for (const auto& step : steps) {
                int code = 0;
                const std::string output = capture(copy, step.command, code);
                if (code != 0) {
                    return RefusedValue{p, v,
                                        fmt::format("{} refuses this value (exit code {}): {}",
                                                    step.app, code, errorText(output, editedFile))};
                }
            }
            fs::remove_all(copy);
        }
    }
    return std::nullopt;
}

} // namespace mps
