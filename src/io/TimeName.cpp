#include "io/TimeName.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fmt/core.h>
#include <system_error>

namespace mps {

std::string timeName(double time, int precision) {
    if (!std::isfinite(time)) {
        throw Error(fmt::format("timeName: time {} is not a finite number", time));
    }
    if (precision < 1 || precision > 17) {
        throw Error(fmt::format("timeName: precision {} outside 1..17", precision));
    }
    if (time == 0.0) {
        return "0"; // also for -0.0, which "%g" would print as "-0"
    }
    // "%g" (not fmt's shortest round-trip form) because rounding to `precision` digits is the
    // point: 0.1+0.2 must name the directory "0.3", not "0.30000000000000004".
    char buffer[64];
    const int length = std::snprintf(buffer, sizeof(buffer), "%.*g", precision, time);
    return std::string(buffer, static_cast<std::size_t>(length));
}

std::optional<double> parseTimeName(std::string_view name) {
    if (name.empty()) {
        return std::nullopt;
    }
    double value = 0.0;
    const char* end = name.data() + name.size();
    const auto [ptr, ec] = std::from_chars(name.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        return std::nullopt;
    }
    return value;
}

std::vector<std::pair<double, std::filesystem::path>>
listTimeDirectories(const std::filesystem::path& caseDir, const std::string& fileName) {
    std::error_code ec;
    if (!std::filesystem::is_directory(caseDir, ec)) {
        throw Error(fmt::format("case directory '{}' does not exist", caseDir.string()));
    }
    std::vector<std::pair<double, std::filesystem::path>> times;
    std::error_code entryError; // "not there" answers of the checks below are not failures
    for (const auto& entry : std::filesystem::directory_iterator(caseDir, ec)) {
        if (!entry.is_directory(entryError)) {
            continue;
        }
        const auto value = parseTimeName(entry.path().filename().string());
        if (!value) {
            continue;
        }
        if (!fileName.empty() &&
            !std::filesystem::is_regular_file(entry.path() / fileName, entryError)) {
            continue;
        }
        times.emplace_back(*value, entry.path());
    }
    if (ec) {
        throw Error(
            fmt::format("cannot list case directory '{}': {}", caseDir.string(), ec.message()));
    }
    std::sort(times.begin(), times.end());
    return times;
}

} // namespace mps
