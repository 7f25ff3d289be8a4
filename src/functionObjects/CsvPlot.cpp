#include "functionObjects/CsvPlot.hpp"

#include "core/Error.hpp"
#include "functionObjects/CsvFile.hpp"
#include "functionObjects/Gnuplot.hpp"

#include <algorithm>
#include <cstdlib>
#include <fmt/core.h>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace mps {

namespace {

std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t\r");
    return begin == std::string::npos ? ""
                                      : s.substr(begin, s.find_last_not_of(" \t\r") - begin + 1);
}

// The header row's names and the number of lines up to and including it (gnuplot's `skip`).
struct Header {
    std::vector<std::string> names;
    int skip = 0;
    bool hasRows = false;
};

Header readHeader(const fs::path& file) {
    std::ifstream in(file);
    if (!in) {
        throw Error(fmt::format("plot: cannot read {}", file.string()));
    }
    Header h;
    std::string line;
    while (std::getline(in, line)) {
        ++h.skip;
        const std::string t = trim(line);
        if (t.empty() || t[0] == '#') {
            continue;
        }
        std::stringstream row(t);
        for (std::string name; std::getline(row, name, ',');) {
            h.names.push_back(trim(name));
        }
        break;
    }
    while (std::getline(in, line)) {
        if (!trim(line).empty() && trim(line)[0] != '#') {
            h.hasRows = true;
            break;
        }
    }
    return h;
}

int columnOf(const Header& h, const std::string& name, const fs::path& file) {
    const auto it = std::find(h.names.begin(), h.names.end(), name);
    if (it == h.names.end()) {
        std::string list;
        for (const auto& n : h.names) {
            list += (list.empty() ? "" : ", ") + n;
        }
        throw Error(fmt::format("plot: no column '{}' in {}; its columns: {}", name, file.string(),
                                list.empty() ? "none" : list));
    }
    return static_cast<int>(it - h.names.begin()) + 1;
}

} // namespace

std::optional<CsvPlot> CsvPlot::read(const Dictionary& entry, const fs::path& caseDir,
                                     const std::string& name) {
    if (!entry.found("plot")) {
        return std::nullopt;
    }
    const Dictionary d = entry.subDict("plot");
    CsvPlot plot;
    plot.x = d.getOrDefault<std::string>("x", "");
    plot.y = d.getOrDefault<std::vector<std::string>>("y", {});
    plot.title = d.getOrDefault<std::string>("title", name);
    for (const auto& r : d.dictListOrEmpty("references")) {
        Reference ref;
        const std::string file = r.get<std::string>("file");
        ref.file = caseDir / file;
        if (!fs::is_regular_file(ref.file)) {
            r.fail("file", fmt::format("no file {} (relative to the case)", file));
        }
        ref.x = r.get<std::string>("x");
        ref.y = r.get<std::string>("y");
        ref.scaleX = r.getOrDefault("scaleX", 1.0, Range::positive());
        ref.scaleY = r.getOrDefault("scaleY", 1.0, Range::positive());
        ref.title = r.get<std::string>("title");
        if (trim(ref.title).empty()) {
            r.fail("title", "name the reference's source in its legend");
        }
        plot.references.push_back(std::move(ref));
    }
    return plot;
}

std::optional<std::string> CsvPlot::draw(const fs::path& csv) const {
    if (!fs::is_regular_file(csv)) {
        return "no table yet";
    }
    const Header table = readHeader(csv);
    if (!table.hasRows || table.names.size() < 2) {
        return "no rows yet";
    }
    const int xColumn = x.empty() ? 1 : columnOf(table, x, csv);
    std::vector<int> yColumns;
    if (y.empty()) {
        for (int k = 1; k <= static_cast<int>(table.names.size()); ++k) {
            if (k != xColumn) {
                yColumns.push_back(k);
            }
        }
    } else {
        for (const auto& name : y) {
            yColumns.push_back(columnOf(table, name, csv));
        }
    }
    std::vector<std::string> curves;
    for (const int c : yColumns) {
        curves.push_back(
            fmt::format("{} skip {} using {}:{} with lines linewidth 2 title {}",
                        gnuplot::literal(csv.filename().string()), table.skip, xColumn, c,
                        gnuplot::literal(table.names[static_cast<std::size_t>(c - 1)])));
    }
    for (const auto& ref : references) {
        const Header h = readHeader(ref.file);
        curves.push_back(
            fmt::format("{} skip {} using ({}*${}):({}*${}) with points pointtype 7 title {}",
                        gnuplot::literal(fs::absolute(ref.file).string()), h.skip, ref.scaleX,
                        columnOf(h, ref.x, ref.file), ref.scaleY, columnOf(h, ref.y, ref.file),
                        gnuplot::literal(ref.title)));
    }
    const fs::path script = fs::path(csv).replace_extension(".gp");
    const fs::path png = fs::path(csv).replace_extension(".png");
    {
        std::ofstream out(script);
        out << "# " << title << " (gnuplot " << script.filename().string()
            << " in this folder redraws " << png.filename().string() << ")\n"
            << gnuplot::pngTerminal(900, 600) << "\n"
            << "set output " << gnuplot::literal(png.filename().string()) << "\n"
            << "set datafile separator ','\nset grid\nset key outside below\n"
            << "set title " << gnuplot::literal(title) << "\n"
            << "set xlabel " << gnuplot::literal(table.names[static_cast<std::size_t>(xColumn - 1)])
            << "\n"
            << "plot ";
        for (std::size_t k = 0; k < curves.size(); ++k) {
            out << (k ? ", \\\n     " : "") << curves[k];
        }
        out << "\n";
    }
    if (auto failure = gnuplot::run(script)) {
        return failure;
    }
    return std::nullopt;
}

} // namespace mps
