// What this machine's memory gives one thread and two: the ceiling of the step's loops, which
// stream arrays far larger than the caches (at 1e6 particles the finest multigrid matrix alone is
// 175 MB). The kernels of McCalpin's STREAM (copy c = a, scale b = s c, add c = a + b, triad
// a = b + s c) and a read-only sum, over arrays of 2^25 doubles (256 MB each), first touched by
// the threads that use them, on mps::parallelFor as the solver's loops are; best of the
// repetitions (interference only adds time). Bytes counted as STREAM counts them (no
// write-allocate traffic).
//
// Usage: memoryBandwidth [--threads "1 2"] [--repetitions 10] [--log2Size 25]
// Prints a Markdown section (bench/run puts it into docs/performance.md).

#include "core/Parallel.hpp"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <fmt/core.h>
#include <iostream>
#include <iterator>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace {

const char* const kernelNames[] = {"copy", "scale", "add", "triad", "sum"};
// Arrays read plus arrays written, per element.
constexpr int kernelArrays[] = {2, 2, 3, 3, 1};

std::vector<int> parseList(const std::string& text) {
    std::vector<int> values;
    std::istringstream in(text);
    for (int v = 0; in >> v;) {
        values.push_back(v);
    }
    return values;
}

template <class Run>
double bestSeconds(int repetitions, Run&& run) {
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repetitions; ++r) {
        const auto start = std::chrono::steady_clock::now();
        run();
        best = std::min(
            best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
}

} // namespace

int main(int argc, char** argv) {
    std::vector<int> threads = {1, 2};
    int repetitions = 10;
    int log2Size = 25;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        if (key == "--threads") {
            threads = parseList(argv[i + 1]);
        } else if (key == "--repetitions") {
            repetitions = std::max(1, std::atoi(argv[i + 1]));
        } else if (key == "--log2Size") {
            log2Size = std::clamp(std::atoi(argv[i + 1]), 10, 30);
        } else {
            std::cerr << "memoryBandwidth: unknown option " << key << "\n";
            return 1;
        }
    }
    const std::size_t n = std::size_t{1} << log2Size;
    // Not std::vector: its value-initialisation would touch every page on the main thread.
    std::unique_ptr<double[]> a(new double[n]);
    std::unique_ptr<double[]> b(new double[n]);
    std::unique_ptr<double[]> c(new double[n]);
    std::vector<double> partial(n / mps::parallelThreshold + 1);
    const double s = 3.0;
    constexpr std::size_t kernels = std::size(kernelNames);
    std::vector<std::vector<double>> gbPerSecond(kernels);
    double checksum = 0.0;
    for (const int t : threads) {
        mps::setThreadCount(t);
        mps::parallelFor(n, [&](std::size_t i) {
            a[i] = 1.0;
            b[i] = 2.0;
            c[i] = 0.0;
        });
        const double seconds[] = {
            bestSeconds(repetitions,
                        [&] { mps::parallelFor(n, [&](std::size_t i) { c[i] = a[i]; }); }),
            bestSeconds(repetitions,
                        [&] { mps::parallelFor(n, [&](std::size_t i) { b[i] = s * c[i]; }); }),
            bestSeconds(repetitions,
                        [&] { mps::parallelFor(n, [&](std::size_t i) { c[i] = a[i] + b[i]; }); }),
            bestSeconds(
                repetitions,
                [&] { mps::parallelFor(n, [&](std::size_t i) { a[i] = b[i] + s * c[i]; }); }),
            bestSeconds(repetitions,
                        [&] { // read only: one sum per block, as deterministicSum adds
                            mps::parallelFor(partial.size(), [&](std::size_t block) {
                                const std::size_t end =
                                    std::min(n, (block + 1) * mps::parallelThreshold);
                                double sum = 0.0;
                                for (std::size_t i = block * mps::parallelThreshold; i < end; ++i) {
                                    sum += a[i];
                                }
                                partial[block] = sum;
                            });
                            checksum += partial[0];
                        }),
        };
        for (std::size_t k = 0; k < kernels; ++k) {
            gbPerSecond[k].push_back(static_cast<double>(kernelArrays[k]) *
                                     static_cast<double>(n * sizeof(double)) / seconds[k] / 1e9);
        }
    }

    std::cout << fmt::format(
        "Arrays of {} doubles ({} MB each), best of {} repetitions; GB/s "
        "as STREAM counts bytes (the read kernel's first block sums to {:.6g}: "
        "printed so that its reads are not optimised away).\n\n",
        n, n * sizeof(double) / (1u << 20), repetitions, checksum);
    std::string header = "| kernel |";
    std::string rule = "|---|";
    for (const int t : threads) {
        header += fmt::format(" {} thread{} [GB/s] |", t, t == 1 ? "" : "s");
        rule += "---|";
    }
    if (threads.size() > 1) {
        header += fmt::format(" {} threads / {} |", threads.back(), threads.front());
        rule += "---|";
    }
    std::cout << header << "\n" << rule << "\n";
    for (std::size_t k = 0; k < kernels; ++k) {
        std::string line = fmt::format("| {} |", kernelNames[k]);
        for (const double g : gbPerSecond[k]) {
            line += fmt::format(" {:.1f} |", g);
        }
        if (threads.size() > 1) {
            line += fmt::format(" {:.2f} |", gbPerSecond[k].back() / gbPerSecond[k].front());
        }
        std::cout << line << "\n";
    }
    return 0;
}
