#include "functionObjects/RequestedTimes.hpp"

#include "core/Dictionary.hpp"
#include "core/Log.hpp"
#include "functionObjects/CsvFile.hpp"
#include "io/CsvColumns.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace mps {

RequestedTimes::RequestedTimes(const Dictionary& dict, std::string owner)
    : owner_(std::move(owner)), times_(dict.getOrDefault<std::vector<double>>("times", {})) {
    if (dict.found("times") && times_.empty()) {
        dict.fail("times", "an empty list: give at least one time, or leave 'times' out to "
                           "evaluate every execution");
    }
    std::sort(times_.begin(), times_.end());
    for (std::size_t k = 1; k < times_.size(); ++k) {
        if (matches(times_[k], times_[k - 1])) {
            dict.fail("times", fmt::format("times {} and {} are the same within the matching "
                                           "tolerance 1e-9 max(1, t)",
                                           times_[k - 1], times_[k]));
        }
    }
    done_.assign(times_.size(), 0);
}

RequestedTimes::~RequestedTimes() {
    std::vector<std::string> missed;
    for (std::size_t k = 0; k < times_.size(); ++k) {
        if (!done_[k] && times_[k] >= firstTime_ && times_[k] <= lastTime_) {
            missed.push_back(CsvFile::formatNumber(times_[k]));
        }
    }
    if (!missed.empty()) {
        Log::warning("function object {}: no execution at the requested time(s) {} although the "
                     "run passed them; request written times (or times the solver lands on)",
                     owner_, joined(missed));
    }
}

bool RequestedTimes::matches(double time, double requested) {
    return std::abs(time - requested) <= 1e-9 * std::max(1.0, std::abs(requested));
}

bool RequestedTimes::due(double time) {
    firstTime_ = std::min(firstTime_, time);
    lastTime_ = std::max(lastTime_, time);
    if (times_.empty()) {
        return true;
    }
    bool any = false;
    for (std::size_t k = 0; k < times_.size(); ++k) {
        if (!done_[k] && matches(time, times_[k])) {
            done_[k] = 1;
            any = true;
        }
    }
    return any;
}

std::string RequestedTimes::describe() const {
    if (times_.empty()) {
        return "evaluated at every execution";
    }
    std::vector<std::string> t;
    for (double v : times_) {
        t.push_back(CsvFile::formatNumber(v));
    }
    return fmt::format("evaluated once at each of the times {} s (matched within 1e-9 max(1, t))",
                       joined(t));
}

} // namespace mps
