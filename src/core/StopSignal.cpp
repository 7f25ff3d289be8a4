#include "core/StopSignal.hpp"

#include <atomic>
#include <csignal>

namespace mps {

namespace {
std::atomic<int> received{0};

extern "C" void onSignal(int sig) {
    if (received.exchange(sig) != 0) {
        std::signal(sig, SIG_DFL); // second signal: default action next time
    }
}
} // namespace

void StopSignal::install() {
    std::signal(SIGINT, onSignal);
    std::signal(SIGTERM, onSignal);
}

bool StopSignal::requested() {
    return received.load() != 0;
}

int StopSignal::signal() {
    return received.load();
}

} // namespace mps
