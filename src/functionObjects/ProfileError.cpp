#include "functionObjects/ProfileError.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "io/CsvColumns.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <fstream>
#include <limits>

namespace mps {

namespace {

// Heights of the profile; its horizontal points go to `points`.
template <int Dim>
std::vector<double> readProfile(const Dictionary& dict, const std::filesystem::path& file,
                                std::vector<Vector<Dim - 1>>& points) {
    const std::vector<std::string> wanted =
        Dim == 2 ? std::vector<std::string>{"x", "y"} : std::vector<std::string>{"x", "y", "z"};
    const auto columns =
        readCsvColumns(dict, "reference", file, wanted, "reference profile").values;
    for (std::size_t k = 0; k < columns[0].size(); ++k) {
        Vector<Dim - 1> p;
        for (int d = 0; d < Dim - 1; ++d) {
            p[d] = columns[static_cast<std::size_t>(d)][k];
        }
        points.push_back(p);
    }
    return columns.back();
}

std::string referenceName(const Dictionary& dict) {
    const auto name = dict.get<std::string>("reference");
    if (trimmed(name).empty()) {
        dict.fail("reference", "expected the name of a CSV file (relative to the case)");
    }
    return name;
}

template <int Dim>
std::vector<double> readTimes(const Dictionary& dict) {
    auto times = dict.getOrDefault<std::vector<double>>("times", {});
    if (dict.found("times") && times.empty()) {
        dict.fail("times", "an empty list: give at least one time, or leave 'times' out to "
                           "evaluate every execution");
    }
    std::sort(times.begin(), times.end());
    for (std::size_t k = 1; k < times.size(); ++k) {
        if (ProfileError<Dim>::matches(times[k], times[k - 1])) {
            dict.fail("times", fmt::format("times {} and {} are the same within the matching "
                                           "tolerance 1e-9 max(1, t)",
                                           times[k - 1], times[k]));
        }
    }
    return times;
}

} // namespace

template <int Dim>
ProfileError<Dim>::ProfileError(const std::string& name, const Dictionary& dict,
                                const FunctionObjectContext& context)
    : FunctionObject<Dim>(name), referenceName_(referenceName(dict)),
      heights_(readProfile<Dim>(dict, context.caseDir / referenceName_, points_)),
      maxHeight_(*std::max_element(heights_.begin(), heights_.end())), times_(readTimes<Dim>(dict)),
      done_(times_.size(), 0), surface_(dict, context, name),
      csv_(CsvFile::postProcessingPath(context.caseDir, context.startTime, name), comments(),
           {{"time", "s"},
            {"maxAbsError", "m"},
            {"rmsError", "m"},
            {"maxRelError", "-"},
            {"points", "-"}}) {}

template <int Dim>
ProfileError<Dim>::~ProfileError() {
    std::vector<std::string> missed;
    for (std::size_t k = 0; k < times_.size(); ++k) {
        if (!done_[k] && times_[k] >= firstTime_ && times_[k] <= lastTime_) {
            missed.push_back(CsvFile::formatNumber(times_[k]));
        }
    }
    if (!missed.empty()) {
        Log::warning("function object '{}' (profileError): no execution at the requested "
                     "time(s) {} although the run passed them; request written times (or "
                     "times the solver lands on)",
                     this->name(), joined(missed));
    }
}

template <int Dim>
bool ProfileError<Dim>::matches(double time, double requested) {
    return std::abs(time - requested) <= 1e-9 * std::max(1.0, std::abs(requested));
}

template <int Dim>
bool ProfileError<Dim>::due(double time) {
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

template <int Dim>
std::vector<std::string> ProfileError<Dim>::comments() const {
    const auto num = [](double v) { return fmt::format("{:.10g}", v); };
    const char* h = Dim == 2 ? "y" : "z";
    std::vector<std::string> lines{
        fmt::format("{}: distance of the free surface from a reference profile (function object "
                    "profileError, docs/functionObjects.md)",
                    this->name()),
        fmt::format("reference profile {}: {} points, max {} = {} m", referenceName_,
                    heights_.size(), h, num(maxHeight_)),
        fmt::format("e_k = H_k - {}_k, H_k = max {} + l0/2 of the fluid with {} < half-width "
                    "(as waveGauge); points = number of k with fluid in the strip",
                    h, h, Dim == 2 ? "|x - x_k|" : "|(x, y) - (x_k, y_k)|"),
        fmt::format("maxAbsError = max |e_k|; rmsError = sqrt(mean e_k^2); maxRelError = "
                    "maxAbsError / max {}_k; nan: no point with fluid",
                    h)};
    for (const auto& line : surface_.describe()) {
        lines.push_back(line);
    }
    if (times_.empty()) {
        lines.push_back("evaluated at every execution");
    } else {
        std::vector<std::string> t;
        for (double v : times_) {
            t.push_back(CsvFile::formatNumber(v));
        }
        lines.push_back(fmt::format("evaluated once at each of the times {} s (matched within "
                                    "1e-9 max(1, t))",
                                    joined(t)));
    }
    return lines;
}

template <int Dim>
typename ProfileError<Dim>::Errors ProfileError<Dim>::measure(const ParticleSet<Dim>& set) {
    surface_.heights(set, points_, computed_);
    Errors e;
    double sum2 = 0.0;
    for (std::size_t k = 0; k < points_.size(); ++k) {
        if (std::isnan(computed_[k])) {
            continue; // no fluid in the strip: nothing to compare
        }
        const double error = computed_[k] - heights_[k];
        ++e.points;
        e.maxAbs = std::max(e.maxAbs, std::abs(error));
        sum2 += error * error;
    }
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (e.points == 0) {
        return {nan, nan, nan, 0};
    }
    e.rms = std::sqrt(sum2 / static_cast<double>(e.points)); // root mean square over K points
    e.maxRel = maxHeight_ > 0.0 ? e.maxAbs / maxHeight_ : nan;
    return e;
}

template <int Dim>
void ProfileError<Dim>::execute(const ParticleSet<Dim>& set, double time) {
    firstTime_ = std::min(firstTime_, time);
    lastTime_ = std::max(lastTime_, time);
    if (!due(time)) {
        return;
    }
    const Errors e = measure(set);
    const std::array<double, 5> row{time, e.maxAbs, e.rms, e.maxRel, static_cast<double>(e.points)};
    csv_.addRow(row);
}

namespace {

template <int Dim>
std::unique_ptr<FunctionObject<Dim>> makeProfileError(const std::string& name,
                                                      const Dictionary& dict,
                                                      const FunctionObjectContext& context) {
    return std::make_unique<ProfileError<Dim>>(name, dict, context);
}

constexpr const char* profileErrorDescription =
    "max, rms and relative distance of the free surface from a reference profile (CSV x, y)";

RegisterModel<FunctionObject<2>::Registry> registerProfileError2{
    {"profileError", {}, profileErrorDescription, makeProfileError<2>}};
RegisterModel<FunctionObject<3>::Registry> registerProfileError3{
    {"profileError", {}, profileErrorDescription, makeProfileError<3>}};

} // namespace

template class ProfileError<2>;
template class ProfileError<3>;

} // namespace mps
