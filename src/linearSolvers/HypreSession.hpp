#pragma once

namespace mps {

//- The process-wide state hypre needs: MPI (Debian's hypre is built against Open MPI) and
//  HYPRE_Init. acquire() starts both on first use, so a run that never builds an AMG hierarchy
//  never touches MPI, and a serial run needs no mpirun (Open MPI's singleton start). MPI is
//  initialised only if nobody has done so yet (MPI_THREAD_FUNNELED: OpenMP threads may exist,
//  only the main thread calls hypre) and, in that case only, finalised at exit, after
//  HYPRE_Finalize. An MPI owner elsewhere in the process keeps MPI_Init/MPI_Finalize to itself.
//
//  Every hypre object lives on MPI_COMM_SELF: each process solves its own whole system (there is
//  no domain decomposition yet), so `mpirun -np 2 mpsFoam` would run two independent copies.
//  An AMG object that outlives main (a static, as in the benchmarks) is not freed through hypre
//  once the session has ended: its memory goes with the process.
class HypreSession {
public:
    //- Start MPI (if needed) and hypre once per process; cheap afterwards. Main thread only.
    //  Throws Error if MPI cannot start.
    static void acquire();

    //- Did acquire() call MPI_Init (rather than find MPI already running)? For tests.
    static bool ownsMpi();

private:
    HypreSession();
    ~HypreSession();
    static HypreSession& instance();

    bool ownsMpi_ = false;
};

} // namespace mps
