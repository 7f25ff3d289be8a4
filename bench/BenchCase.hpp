#pragma once

// Shared by the bench programs that run the damBreak tutorial: a temporary copy of the
// tutorial at a given spacing and end time (no function objects, one write at the end), with
// dictionary lines replaced by text.

#include "core/Error.hpp"

#include <filesystem>
#include <fmt/core.h>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace mps::bench {

namespace fs = std::filesystem;

inline constexpr double columnWidth = 0.146; // L [m], tutorials/damBreak

inline std::string readText(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

inline void writeText(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
}

// Replace the value of a top-level "key: value" line (the tutorial's comment after it is kept
// out of the way by replacing the whole line).
inline void setTopLevel(const fs::path& file, const std::string& key, const std::string& value) {
    const std::regex line("^" + key + ":.*$", std::regex::multiline);
    const std::string text = readText(file);
    if (!std::regex_search(text, line)) {
        throw Error(fmt::format("bench: no '{}:' line in {}", key, file.string()));
    }
    writeText(file, std::regex_replace(text, line, key + ": " + value));
}

//- A copy of the tutorial at l0 = L / divisions, run to endTime; `tag` names the folder.
inline fs::path makeDamBreakCase(const fs::path& tutorial, int divisions, double endTime,
                                 const std::string& tag) {
    std::random_device rd;
    const fs::path dir =
        fs::temp_directory_path() / fmt::format("mps{}-L{}-{}{}", tag, divisions, rd(), rd());
    fs::create_directories(dir);
    for (const char* sub : {"system", "constant"}) {
        fs::copy(tutorial / sub, dir / sub, fs::copy_options::recursive);
    }
    fs::remove(dir / "system/functions.yaml");
    setTopLevel(dir / "system/mpsSchemes.yaml", "particleSpacing",
                fmt::format("{:.10g}", columnWidth / divisions));
    setTopLevel(dir / "system/controlDict.yaml", "endTime", fmt::format("{}", endTime));
    setTopLevel(dir / "system/controlDict.yaml", "writeInterval", fmt::format("{}", endTime));
    setTopLevel(dir / "system/controlDict.yaml", "logInterval", "1000000");
    return dir;
}

//- "20 40 80" -> {20, 40, 80} (a command-line list of spacings as L / l0).
inline std::vector<int> integers(const std::string& text) {
    std::vector<int> out;
    std::istringstream list(text);
    for (int n = 0; list >> n;) {
        out.push_back(n);
    }
    return out;
}

} // namespace mps::bench
