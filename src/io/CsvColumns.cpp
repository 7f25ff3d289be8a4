#include "io/CsvColumns.hpp"

#include "core/Dictionary.hpp"

#include <charconv>
#include <cmath>
#include <fmt/core.h>
#include <fstream>

namespace mps {

std::string trimmed(const std::string& s) {
    const auto first = s.find_first_not_of(" \t");
    if (first == std::string::npos) {
        return {};
    }
    return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::string joined(const std::vector<std::string>& names) {
    std::string s;
    for (const auto& n : names) {
        s += (s.empty() ? "" : ", ") + n;
    }
    return s;
}

namespace {

std::vector<std::string> fieldsOf(const std::string& line) {
    std::vector<std::string> fields;
    std::size_t start = 0;
    while (true) {
        const auto comma = line.find(',', start);
        fields.push_back(trimmed(line.substr(start, comma - start)));
        if (comma == std::string::npos) {
            return fields;
        }
        start = comma + 1;
    }
}

} // namespace

CsvColumns readCsvColumns(const Dictionary& dict, const std::string& key,
                          const std::filesystem::path& file, const std::vector<std::string>& wanted,
                          const std::string& what) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        dict.fail(key, fmt::format("cannot open the {} {}: {}", what, file.string(),
                                   std::filesystem::exists(file) ? "permission denied?"
                                                                 : "file not found"));
    }
    const auto failAt = [&](int line, const std::string& message) {
        dict.fail(key, fmt::format("{}:{}: {}", file.string(), line, message));
    };
    std::vector<std::string> header;
    std::vector<std::size_t> column(wanted.size());
    CsvColumns columns;
    auto& values = columns.values;
    values.resize(wanted.size());
    int lineNumber = 0;
    for (std::string line; std::getline(in, line);) {
        ++lineNumber;
        if (!line.empty() && line.back() == '\r') {
            line.pop_back(); // a file written on Windows
        }
        const std::string text = trimmed(line);
        if (text.empty() || text[0] == '#') {
            continue;
        }
        const auto fields = fieldsOf(text);
        if (header.empty()) {
            header = fields;
            for (std::size_t w = 0; w < wanted.size(); ++w) {
                const auto it = std::find(header.begin(), header.end(), wanted[w]);
                if (it == header.end()) {
                    failAt(lineNumber, fmt::format("no column '{}' in the header row (columns: "
                                                   "{}; needed: {})",
                                                   wanted[w], joined(header), joined(wanted)));
                }
                if (std::find(it + 1, header.end(), wanted[w]) != header.end()) {
                    failAt(lineNumber, fmt::format("column '{}' appears twice", wanted[w]));
                }
                column[w] = static_cast<std::size_t>(it - header.begin());
            }
            continue;
        }
        if (fields.size() != header.size()) {
            failAt(lineNumber,
                   fmt::format("{} fields, the header row has {}", fields.size(), header.size()));
        }
        for (std::size_t w = 0; w < wanted.size(); ++w) {
            const std::string& f = fields[column[w]];
            double v = 0.0;
            const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v);
            if (f.empty() || ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v)) {
                failAt(lineNumber,
                       fmt::format("column '{}': '{}' is not a finite number", wanted[w], f));
            }
            values[w].push_back(v);
        }
        columns.lines.push_back(lineNumber);
    }
    if (header.empty() || values[0].empty()) {
        dict.fail(key, fmt::format("{}: {}", file.string(),
                                   header.empty() ? "no header row (column names)"
                                                  : "no data rows after the header row"));
    }
    return columns;
}

} // namespace mps
