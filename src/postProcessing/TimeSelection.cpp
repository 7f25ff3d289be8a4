#include "postProcessing/TimeSelection.hpp"

#include "core/Error.hpp"
#include "io/TimeName.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <sstream>

namespace mps {

namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();

std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t");
    if (begin == std::string::npos) {
        return "";
    }
    return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

double parseTime(const std::string& item, const std::string& part) {
    const auto value = parseTimeName(part);
    if (!value) {
        throw Error(fmt::format("time selection '{}': '{}' is not a time", item, part));
    }
    return *value;
}

bool same(double a, double b) {
    return std::abs(a - b) <= 1e-9 * std::max({1.0, std::abs(a), std::abs(b)});
}

std::string listTimes(const std::vector<std::pair<double, std::filesystem::path>>& written) {
    if (written.empty()) {
        return "none";
    }
    std::string out;
    for (const auto& [time, path] : written) {
        out += (out.empty() ? "" : ", ") + path.filename().string();
    }
    return out;
}

} // namespace

TimeSelection::TimeSelection(const std::string& text, bool latestOnly)
    : text_(trim(text)), latestOnly_(latestOnly) {
    if (latestOnly_ && !text_.empty()) {
        throw Error("-time and -latestTime exclude each other: give one of them");
    }
    std::stringstream items(text_);
    for (std::string item; std::getline(items, item, ',');) {
        item = trim(item);
        if (item.empty()) {
            throw Error(fmt::format("time selection '{}': empty item", text_));
        }
        const auto colon = item.find(':');
        if (colon == std::string::npos) {
            const double t = parseTime(item, item);
            items_.push_back({t, t, true});
            continue;
        }
        const std::string low = trim(item.substr(0, colon));
        const std::string high = trim(item.substr(colon + 1));
        if (high.find(':') != std::string::npos) {
            throw Error(fmt::format("time selection '{}': a range has one ':'", item));
        }
        Item range{low.empty() ? -infinity : parseTime(item, low),
                   high.empty() ? infinity : parseTime(item, high), false};
        if (range.low > range.high) {
            throw Error(
                fmt::format("time selection '{}': the range is empty (start after end)", item));
        }
        items_.push_back(range);
    }
}

std::vector<std::pair<double, std::filesystem::path>>
TimeSelection::select(const std::vector<std::pair<double, std::filesystem::path>>& written) const {
    if (written.empty()) {
        throw Error("no written times in the case (no <time>/particles.vtu): run the solver or "
                    "the particle generator first");
    }
    if (latestOnly_) {
        return {written.back()};
    }
    if (items_.empty()) {
        return written;
    }
    std::vector<bool> chosen(written.size(), false);
    for (const auto& item : items_) {
        bool found = false;
        for (std::size_t k = 0; k < written.size(); ++k) {
            const double t = written[k].first;
            const bool match = item.single ? same(t, item.low)
                                           : (t >= item.low || same(t, item.low)) &&
                                                 (t <= item.high || same(t, item.high));
            if (match) {
                chosen[k] = true;
                found = true;
            }
        }
        if (item.single && !found) {
            throw Error(fmt::format("time selection '{}': {} is not a written time; written "
                                    "times: {}",
                                    text_, timeName(item.low, 12), listTimes(written)));
        }
    }
    std::vector<std::pair<double, std::filesystem::path>> out;
    for (std::size_t k = 0; k < written.size(); ++k) {
        if (chosen[k]) {
            out.push_back(written[k]);
        }
    }
    if (out.empty()) {
        throw Error(fmt::format("time selection '{}' matches no written time; written times: {}",
                                text_, listTimes(written)));
    }
    return out;
}

} // namespace mps
