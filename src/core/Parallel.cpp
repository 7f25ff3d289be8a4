#include "core/Parallel.hpp"

#include "core/Error.hpp"

#include <fmt/core.h>
#ifdef _OPENMP
#include <omp.h>
#endif

namespace mps {

int threadCount() {
#ifdef _OPENMP
    return omp_get_max_threads();
#else
    return 1;
#endif
}

void setThreadCount(int n) {
    if (n < 1) {
        throw Error(fmt::format("-threads {}: the number of threads must be at least 1", n));
    }
#ifdef _OPENMP
    omp_set_num_threads(n);
#endif
}

int threadIndex() {
#ifdef _OPENMP
    return omp_get_thread_num();
#else
    return 0;
#endif
}

int teamSize() {
#ifdef _OPENMP
    return omp_get_num_threads();
#else
    return 1;
#endif
}

} // namespace mps
