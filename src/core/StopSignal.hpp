#pragma once

namespace mps {

//- SIGINT and SIGTERM ask a run to stop at the end of the current step (it then writes its
//  state and exits 0) instead of killing it mid-write. A second signal of either kind restores
//  the default action, so an impatient user can still kill the process.
class StopSignal {
public:
    static void install();
    static bool requested();
    //- Which signal was received (0 if none).
    static int signal();
};

} // namespace mps
