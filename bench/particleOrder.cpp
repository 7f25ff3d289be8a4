// What keeping the particles in cell order buys (controlDict reorderInterval; docs/performance.md
// "Particles kept in cell order").
//
// 1. Order of the start: the damBreak tutorial at L/N (default N = 200: 92k particles, 80k fluid)
//    from 0 to --endTime (0.002 s: the first 9 steps), one thread, its generated particles in
//    three orders: as generated (walls, dummies, fluid, each block row by row: nearly cell order)
//    and never sorted; randomly permuted (the order a long run drifts towards without sorting) and
//    never sorted; the same permutation sorted by cell at the first step (reorderInterval 20).
// 2. Drift over a run: the tutorial at L/M (default M = 60: 10.9k particles) from 0 to
//    --driftEnd (0.4 s: collapse, impact on the far wall, the jet up it; at L/60 and L/80 the run
//    stops near 0.47 s, a particle of the jet leaving the domain box), never sorted and sorted
//    every 20 steps: ms per step of each stage over the whole run. On the unsorted run's written
//    times (every quarter of the run) one neighbour build (NeighbourSearch::build, the list
//    radius 3.1 l0) on the snapshot as written against the same snapshot sorted as the solver
//    sorts (cells of l0), best of 5; the sort itself (binning and ParticleSet::reorder); and the
//    mean index distance |i - j| of the neighbour pairs (what the caches see).
//
// Usage: particleOrder [--divisions 200] [--endTime 0.002] [--driftDivisions 60]
//                      [--driftEnd 0.4] [--skipDrift]
// Prints a Markdown section (bench/run puts it into docs/performance.md).

#include "BenchCase.hpp"
#include "core/Application.hpp"
#include "core/Log.hpp"
#include "core/StageClock.hpp"
#include "generation/GenerateCase.hpp"
#include "io/TimeName.hpp"
#include "io/VtuReader.hpp"
#include "io/VtuWriter.hpp"
#include "neighbourSearch/CellList.hpp"
#include "neighbourSearch/NeighbourSearch.hpp"
#include "solver/Simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fmt/core.h>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct Row {
    std::string label;
    int steps = 0;
    double iterations = 0.0; // of the pressure solver, mean per step
    mps::StageTimes perStep; // seconds per step
};

Row run(const fs::path& dir, const std::string& label) {
    mps::Log::setQuiet(true);
    mps::Simulation<2> simulation({dir, false});
    const int code = simulation.run();
    mps::Log::setQuiet(false);
    if (code != 0) {
        throw mps::Error(fmt::format("particleOrder: the run '{}' failed (exit code {}); see {}",
                                     label, code, dir.string()));
    }
    Row row{label, simulation.stepsRun(), 0.0, {}};
    const auto& t = simulation.stageTimes();
    const double s = 1.0 / std::max(1, row.steps);
    row.iterations = static_cast<double>(simulation.pressureIterations()) * s;
    row.perStep = t.scaled(s);
    return row;
}

// A case of the tutorial at L/n to `end`, particles generated, sorted every `interval` steps.
fs::path makeCase(int n, double end, int interval, const std::string& tag) {
    const fs::path tutorial = fs::path(MPS_SOURCE_DIR) / "tutorials/damBreak";
    const fs::path dir = mps::bench::makeDamBreakCase(tutorial, n, end, tag);
    mps::bench::setTopLevel(dir / "system/controlDict.yaml", "reorderInterval",
                            std::to_string(interval));
    mps::Log::setQuiet(true);
    mps::generateCase({dir, false});
    mps::Log::setQuiet(false);
    return dir;
}

// The generated particles of `dir` in a random order (fixed seed: every run the same).
void shuffleStart(const fs::path& dir) {
    const fs::path file = dir / "0/particles.vtu";
    double time = 0.0;
    auto set = mps::readVtu<2>(file, &time);
    std::vector<mps::Index> order(set.size());
    std::iota(order.begin(), order.end(), mps::Index{0});
    std::shuffle(order.begin(), order.end(), std::mt19937(20261218));
    set.reorder(order);
    mps::writeVtu(file, set, time);
}

std::string stageCells(const mps::StageTimes& t) {
    const double total = t.total();
    const auto cell = [total](double part) {
        return fmt::format("{:.3g} ({:.0f}%)", 1e3 * part, 100.0 * part / total);
    };
    return fmt::format("{:.3g} | {} | {} | {} | {} | {} | {} | {}", 1e3 * total, cell(t.search),
                       cell(t.explicitStep), cell(t.pressureAssembly), cell(t.pressureSolve),
                       cell(t.correction), cell(t.other), cell(t.output));
}

void printRows(const std::vector<Row>& rows) {
    std::cout << "| order | steps | PPE iterations/step | ms/step | search | explicit | PPE "
                 "assembly | PPE solve | correction | other | output |\n";
    std::cout << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
        std::cout << fmt::format("| {} | {} | {:.1f} | {} |\n", r.label, r.steps, r.iterations,
                                 stageCells(r.perStep));
    }
}

struct Snapshot {
    double time = 0.0;
    double buildAsWritten = 0.0; // [s], best of 5
    double buildSorted = 0.0;
    double sort = 0.0;              // [s]: binning in cells of l0 and ParticleSet::reorder
    double distanceAsWritten = 0.0; // mean |i - j| over the neighbour pairs
    double distanceSorted = 0.0;
};

double bestBuild(mps::NeighbourSearch<2>& search, const mps::ParticleSet<2>& set,
                 mps::NeighbourList& list) {
    double best = std::numeric_limits<double>::infinity();
    for (int repeat = 0; repeat < 5; ++repeat) {
        mps::StageClock clock;
        search.build(set.positions(), list);
        best = std::min(best, clock.lap());
    }
    return best;
}

double meanIndexDistance(const mps::NeighbourList& list) {
    double sum = 0.0;
    for (std::size_t i = 0; i < list.size(); ++i) {
        for (const mps::Index j : list.of(i)) {
            sum += std::abs(static_cast<double>(j) - static_cast<double>(i));
        }
    }
    return sum / static_cast<double>(std::max<std::size_t>(1, list.pairCount()));
}

Snapshot measureSnapshot(const fs::path& dir, double time) {
    const auto schemes = mps::MpsSchemes<2>::read(dir);
    auto set = mps::readVtu<2>(dir / mps::timeName(time) / "particles.vtu");
    mps::NeighbourSearch<2> search(schemes.reLargest());
    mps::NeighbourList list;
    Snapshot s;
    s.time = time;
    s.buildAsWritten = bestBuild(search, set, list);
    s.distanceAsWritten = meanIndexDistance(list);
    mps::StageClock clock;
    mps::CellList<2> cells(schemes.particleSpacing); // as ProjectionStep sorts
    cells.bin(set.positions());
    set.reorder(cells.order());
    s.sort = clock.lap();
    s.buildSorted = bestBuild(search, set, list);
    s.distanceSorted = meanIndexDistance(list);
    return s;
}

} // namespace

int main(int argc, char** argv) {
    int divisions = 200;
    double endTime = 0.002;
    int driftDivisions = 60;
    double driftEnd = 0.4;
    bool skipDrift = false;
    const mps::bench::CommandLine commandLine(
        "particleOrder [--divisions 200] [--endTime 0.002] [--driftDivisions 60] "
        "[--driftEnd 0.4] [--skipDrift]",
        {{"--divisions", &divisions},
         {"--endTime", &endTime},
         {"--driftDivisions", &driftDivisions},
         {"--driftEnd", &driftEnd},
         {"--skipDrift", &skipDrift}});
    if (!commandLine.parse(argc, argv)) {
        return 1;
    }
    try {
        std::vector<Row> start;
        std::size_t particles = 0;
        for (const auto& [label, shuffled, interval] :
             {std::tuple{"as generated, never sorted", false, 0},
              std::tuple{"shuffled, never sorted", true, 0},
              std::tuple{"shuffled, sorted every 20 steps", true, 20}}) {
            std::cerr << fmt::format("particleOrder: L/{} to {} s, {}\n", divisions, endTime,
                                     label);
            const fs::path dir = makeCase(divisions, endTime, interval, "ParticleOrder");
            if (shuffled) {
                shuffleStart(dir);
            }
            particles = mps::readVtu<2>(dir / "0/particles.vtu").size();
            // best of 3 whole runs: on a shared machine interference only ever adds time
            Row best;
            for (int repeat = 0; repeat < 3; ++repeat) {
                fs::remove_all(dir / mps::timeName(endTime));
                Row row = run(dir, label);
                if (repeat == 0 || row.perStep.total() < best.perStep.total()) {
                    best = row;
                }
            }
            start.push_back(best);
            fs::remove_all(dir);
        }
        std::cout << fmt::format("Dam break (tutorials/damBreak settings) at L/{} ({} "
                                 "particles), 0 to {} s, one thread, its particles in three "
                                 "orders at the start (best of 3 runs):\n\n",
                                 divisions, particles, endTime);
        printRows(start);
        if (skipDrift) {
            return 0;
        }

        std::vector<Row> drift;
        std::vector<Snapshot> snapshots;
        for (const int interval : {0, 20}) {
            const std::string label =
                interval == 0 ? "never sorted" : fmt::format("sorted every {} steps", interval);
            std::cerr << fmt::format("particleOrder: L/{} to {} s, {}\n", driftDivisions, driftEnd,
                                     label);
            const fs::path dir = makeCase(driftDivisions, driftEnd, interval, "ParticleDrift");
            mps::bench::setTopLevel(dir / "system/controlDict.yaml", "writeInterval",
                                    fmt::format("{}", driftEnd / 4));
            drift.push_back(run(dir, label));
            if (interval == 0) {
                for (int q = 0; q <= 4; ++q) {
                    snapshots.push_back(measureSnapshot(dir, driftEnd * q / 4));
                }
            }
            fs::remove_all(dir);
        }
        std::cout << fmt::format("\nDam break at L/{}, 0 to {} s, one thread, the whole run:\n\n",
                                 driftDivisions, driftEnd);
        printRows(drift);
        std::cout << "\nThe never-sorted run's written times: one neighbour build (best of 5) "
                     "and the mean index distance |i - j| of the neighbour pairs, as written "
                     "and sorted as the solver sorts (cells of l0), and the sort itself:\n\n";
        std::cout << "| time [s] | build as written [ms] | build sorted [ms] | ratio | sort [ms] "
                     "| mean pair distance as written | sorted |\n";
        std::cout << "|---|---|---|---|---|---|---|\n";
        for (const auto& s : snapshots) {
            std::cout << fmt::format(
                "| {:.4g} | {:.3g} | {:.3g} | {:.2f} | {:.3g} | {:.0f} | {:.0f} |\n", s.time,
                1e3 * s.buildAsWritten, 1e3 * s.buildSorted, s.buildAsWritten / s.buildSorted,
                1e3 * s.sort, s.distanceAsWritten, s.distanceSorted);
        }
    } catch (const std::exception& e) {
        std::cerr << e.what() << '\n';
        return 1;
    }
    return 0;
}
