#pragma once

#include "core/Application.hpp"
#include "core/Log.hpp"
#include "generation/GenerateCase.hpp"
#include "io/TimeName.hpp"
#include "io/VtuReader.hpp"
#include "solver/Simulation.hpp"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace mps::test {

//- A copy of a case (from tests/cases or tutorials) in a fresh temporary directory, removed at
//  the end of the test; dictionaries are edited by exact text replacement.
class ScratchCase {
public:
    explicit ScratchCase(const std::filesystem::path& source) {
        std::random_device rd;
        dir_ = std::filesystem::temp_directory_path() /
               ("mpsRegression-" + std::to_string(rd()) + "-" + std::to_string(rd()));
        std::filesystem::create_directories(dir_);
        for (const char* sub : {"system", "constant", "validation"}) {
            if (std::filesystem::exists(source / sub)) { // validation: reference data of plots
                std::filesystem::copy(source / sub, dir_ / sub,
                                      std::filesystem::copy_options::recursive);
            }
        }
    }
    ~ScratchCase() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    ScratchCase(const ScratchCase&) = delete;
    ScratchCase& operator=(const ScratchCase&) = delete;

    const std::filesystem::path& dir() const { return dir_; }

    //- Replace `from` by `to` in a dictionary; the test fails if `from` is not there.
    void edit(const std::string& file, const std::string& from, const std::string& to) {
        std::ifstream in(dir_ / file);
        std::stringstream buffer;
        buffer << in.rdbuf();
        std::string text = buffer.str();
        const auto at = text.find(from);
        ASSERT_NE(at, std::string::npos) << "'" << from << "' not in " << file;
        text.replace(at, from.size(), to);
        std::ofstream(dir_ / file) << text;
    }
    void append(const std::string& file, const std::string& text) {
        std::ofstream(dir_ / file, std::ios::app) << text;
    }

    void generate() const {
        Log::setQuiet(true);
        generateCase({dir_, false});
        Log::setQuiet(false);
    }
    //- Run the solver in-process; returns its exit code (0, or 3 for a blow-up).
    int solve() const {
        Log::setQuiet(true);
        Simulation<2> simulation({dir_, false});
        const int code = simulation.run();
        Log::setQuiet(false);
        return code;
    }
    ParticleSet<2> at(double time) const {
        return readVtu<2>(dir_ / timeName(time) / "particles.vtu");
    }
    std::string read(const std::string& file) const {
        std::ifstream in(dir_ / file);
        std::stringstream buffer;
        buffer << in.rdbuf();
        return buffer.str();
    }

private:
    std::filesystem::path dir_;
};

//- The rows of a CSV table (comment lines and the "time,..." header skipped), each as its
//  numbers: how the tests read a function object's table.
inline std::vector<std::vector<double>> csvRows(const std::string& table) {
    std::vector<std::vector<double>> rows;
    std::istringstream in(table);
    for (std::string line; std::getline(in, line);) {
        if (line.empty() || line[0] == '#' || line.rfind("time", 0) == 0) {
            continue;
        }
        std::vector<double> row;
        std::istringstream fields(line);
        for (std::string field; std::getline(fields, field, ',');) {
            row.push_back(std::stod(field));
        }
        rows.push_back(row);
    }
    return rows;
}

inline std::filesystem::path sourceDir() {
    return MPS_SOURCE_DIR;
}

} // namespace mps::test
