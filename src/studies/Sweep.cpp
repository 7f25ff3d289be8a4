#include "studies/Sweep.hpp"

#include "core/Error.hpp"

#include <cctype>
#include <fmt/core.h>
#include <regex>
#include <set>

namespace mps {

namespace {

// Letters, digits, '.', '+' and '-' only; keys of a flow map are dropped ("{type: PCG, maxIter:
// 50}" -> "PCG-50"), runs of '-' collapse and none is left at either end.
std::string sanitise(const std::string& text) {
    static const std::regex mapKey("[A-Za-z_][A-Za-z0-9_]*:\\s*");
    const std::string values = std::regex_replace(text, mapKey, "");
    std::string out;
    for (const char c : values) {
        const bool keep =
            std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '+' || c == '-';
        if (keep) {
            out += c;
        } else if (!out.empty() && out.back() != '-') {
            out += '-';
        }
    }
    while (!out.empty() && out.back() == '-') {
        out.pop_back();
    }
    return out;
}

std::string leaf(const std::string& key) {
    return key.substr(key.rfind('.') + 1);
}

} // namespace

std::vector<StudyRun> expandSweep(const std::vector<StudyParameter>& parameters) {
    std::vector<StudyRun> runs{StudyRun{}};
    for (const auto& parameter : parameters) {
        std::vector<StudyRun> next;
        for (const auto& run : runs) {
            for (const auto& value : parameter.values) {
                StudyRun extended = run;
                extended.settings.emplace_back(parameter.key, value);
                extended.name += (extended.name.empty() ? "" : "_") +
                                 sanitise(leaf(parameter.key)) + "-" + sanitise(value);
                next.push_back(std::move(extended));
            }
        }
        runs = std::move(next);
    }
    std::set<std::string> names;
    for (const auto& run : runs) {
        if (!names.insert(run.name).second) {
            throw Error(fmt::format("study: two runs would be named '{}' (repeated values, or "
                                    "swept keys whose last parts and values read the same)",
                                    run.name));
        }
    }
    return runs;
}

} // namespace mps
