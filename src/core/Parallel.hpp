#pragma once

#include <cstddef>
#include <exception>

namespace mps {

//- Threads of the parallel loops (OpenMP): the -threads option of the applications, else
//  OMP_NUM_THREADS, else every core. 1 when built without OpenMP.
int threadCount();
//- Use n threads from now on (n >= 1).
void setThreadCount(int n);

//- Inside a parallel region: this thread's number in [0, teamSize()) and the team's size (0 and
//  1 outside one, or without OpenMP).
int threadIndex();
int teamSize();

//- Below this many items a loop runs on one thread: the fork costs more than it saves.
inline constexpr std::size_t parallelThreshold = 2048;

namespace detail {

template <class Body>
void parallelForIf(std::size_t n, bool parallel, Body&& body) {
    std::exception_ptr error;
    std::size_t errorAt = n;
#pragma omp parallel for schedule(static) if (parallel)
    for (std::size_t i = 0; i < n; ++i) {
        try {
            body(i);
        } catch (...) {
#pragma omp critical(mpsParallelForError)
            if (i < errorAt) {
                errorAt = i;
                error = std::current_exception();
            }
        }
    }
    if (error) {
        std::rethrow_exception(error);
    }
}

} // namespace detail

//- body(i) for every i in [0, n), spread over the threads (static schedule). Each i must write
//  only its own outputs: then the result does not depend on the thread count. An exception of a
//  body is rethrown after the loop (the one of the lowest i, so the message is deterministic).
template <class Body>
void parallelFor(std::size_t n, Body&& body) {
    detail::parallelForIf(n, n >= parallelThreshold, body);
}

//- parallelFor for a few coarse items (blocks of thousands of rows each): parallel from two.
template <class Body>
void parallelForBlocks(std::size_t n, Body&& body) {
    detail::parallelForIf(n, n >= 2, body);
}

//- Sum of term(i) over [0, n) in fixed blocks of `sumBlock` items, each added up in order and
//  the block sums added in order: the same bits for any thread count (an OpenMP reduction's
//  order depends on it).
inline constexpr std::size_t sumBlock = 4096;

template <class Term>
double deterministicSum(std::size_t n, Term&& term) {
    const std::size_t blocks = (n + sumBlock - 1) / sumBlock;
    if (blocks <= 1) {
        double s = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            s += term(i);
        }
        return s;
    }
    double partial[256];
    double total = 0.0;
    // Blocks in groups of 256, so no allocation; each group's partials are summed in order.
    for (std::size_t first = 0; first < blocks; first += 256) {
        const std::size_t count = blocks - first < 256 ? blocks - first : 256;
#pragma omp parallel for schedule(static)
        for (std::size_t b = 0; b < count; ++b) {
            const std::size_t begin = (first + b) * sumBlock;
            const std::size_t end = begin + sumBlock < n ? begin + sumBlock : n;
            double s = 0.0;
            for (std::size_t i = begin; i < end; ++i) {
                s += term(i);
            }
            partial[b] = s;
        }
        for (std::size_t b = 0; b < count; ++b) {
            total += partial[b];
        }
    }
    return total;
}

} // namespace mps
