#include "studies/StudyRecord.hpp"

#include "core/Dictionary.hpp"
#include "core/Error.hpp"
#include "functionObjects/CsvFile.hpp"
#include "io/AtomicFile.hpp"

#include <cmath>
#include <fmt/core.h>
#include <fstream>

namespace mps {

namespace {

// YAML-safe quoted text (double quotes; backslash and quote escaped).
std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            out += '\\';
        }
        out += c;
    }
    return out + "\"";
}

// Numbers as YAML reads them back: finite values round-trip, NaN is YAML's .nan.
std::string number(double value) {
    return std::isfinite(value) ? CsvFile::formatNumber(value) : ".nan";
}

} // namespace

void StudyRecord::write(const std::filesystem::path& file) const {
    writeFileAtomically(file, [&](const std::filesystem::path& tmp) {
        std::ofstream out(tmp);
        out << "# written by mpsStudy when the run was over; delete it to redo the run\n";
        out << "run: " << quoted(run.name) << "\n";
        out << "settings:\n";
        for (const auto& [key, value] : run.settings) {
            out << "  " << quoted(key) << ": " << quoted(value) << "\n";
        }
        out << "status: " << status << "\n";
        out << "exitCode: " << exitCode << "\n";
        out << "lastCommand: " << quoted(lastCommand) << "\n";
        out << "wallClock: " << number(wallClock) << "\n";
        out << "steps: " << steps << "\n";
        out << "millisecondsPerStep: " << number(millisecondsPerStep) << "\n";
        out << "successfulTime: " << number(successfulTime) << "\n";
        out << "metrics:" << (metrics.empty() ? " {}" : "") << "\n";
        for (const auto& [name, value] : metrics) {
            out << "  " << name << ": " << number(value) << "\n";
        }
        if (!out) {
            throw Error("cannot write the study record");
        }
    });
}

bool StudyRecord::read(const std::filesystem::path& file, const StudyRun& run,
                       StudyRecord& record) {
    if (!std::filesystem::is_regular_file(file)) {
        return false;
    }
    const auto dict = Dictionary::fromFile(file);
    const auto settings = dict.subDict("settings");
    if (settings.keys().size() != run.settings.size()) {
        return false;
    }
    for (const auto& [key, value] : run.settings) {
        if (!settings.found(key) || settings.get<std::string>(key) != value) {
            return false;
        }
    }
    record = StudyRecord{};
    record.run = run;
    record.status = dict.get<std::string>("status");
    record.exitCode = dict.get<int>("exitCode");
    record.lastCommand = dict.get<std::string>("lastCommand");
    const auto real = [&](const char* key) {
        const auto text = dict.get<std::string>(key);
        return text == ".nan" ? nan : dict.get<double>(key);
    };
    record.wallClock = real("wallClock");
    record.steps = dict.get<int>("steps");
    record.millisecondsPerStep = real("millisecondsPerStep");
    record.successfulTime = real("successfulTime");
    const auto metrics = dict.subDictOrEmpty("metrics");
    for (const auto& name : metrics.keys()) {
        const auto text = metrics.get<std::string>(name);
        record.metrics[name] = text == ".nan" ? nan : metrics.get<double>(name);
    }
    return true;
}

std::vector<std::size_t> paretoFront(const std::vector<StudyRecord>& records,
                                     const std::string& metric) {
    const auto point = [&](const StudyRecord& r, double& time, double& error) {
        const auto it = r.metrics.find(metric);
        if (r.status != "completed" || it == r.metrics.end()) {
            return false;
        }
        time = r.wallClock;
        error = std::abs(it->second);
        return std::isfinite(time) && std::isfinite(error);
    };
    std::vector<std::size_t> front;
    for (std::size_t i = 0; i < records.size(); ++i) {
        double ti = 0.0;
        double ei = 0.0;
        if (!point(records[i], ti, ei)) {
            continue;
        }
        bool dominated = false;
        for (std::size_t j = 0; j < records.size() && !dominated; ++j) {
            double tj = 0.0;
            double ej = 0.0;
            if (j != i && point(records[j], tj, ej)) {
                dominated = tj <= ti && ej <= ei && (tj < ti || ej < ei);
            }
        }
        if (!dominated) {
            front.push_back(i);
        }
    }
    return front;
}

} // namespace mps
