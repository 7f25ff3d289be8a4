#include "linearSolvers/HypreSession.hpp"

#include "core/Error.hpp"

#include <HYPRE_utilities.h>
#include <fmt/core.h>
#include <mpi.h>

namespace mps {

HypreSession::HypreSession() {
    int running = 0;
    MPI_Initialized(&running);
    if (running == 0) {
        int provided = 0;
        const int rc = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
        if (rc != MPI_SUCCESS) {
            throw Error(fmt::format("AMG preconditioner: MPI_Init_thread failed (code {}); hypre "
                                    "needs MPI even for a serial run",
                                    rc));
        }
        ownsMpi_ = true;
    }
    HYPRE_Init();
}

HypreSession::~HypreSession() {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (finalized != 0) {
        return; // another MPI owner finalised first: hypre's host-only state dies with the process
    }
    HYPRE_Finalize();
    if (ownsMpi_) {
        MPI_Finalize();
    }
}

HypreSession& HypreSession::instance() {
    // Constructed on first use, destroyed at exit: the one process-wide object of the solver
    // library besides the registries (MPI can be initialised once per process, never again).
    static HypreSession session;
    return session;
}

void HypreSession::acquire() {
    instance();
}

bool HypreSession::ownsMpi() {
    return instance().ownsMpi_;
}

} // namespace mps
