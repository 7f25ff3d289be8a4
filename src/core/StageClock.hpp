#pragma once

#include <chrono>

namespace mps {

//- Seconds since construction or the last lap(); steady clock.
class StageClock {
public:
    StageClock() : last_(std::chrono::steady_clock::now()) {}
    double lap() {
        const auto now = std::chrono::steady_clock::now();
        const double seconds = std::chrono::duration<double>(now - last_).count();
        last_ = now;
        return seconds;
    }

private:
    std::chrono::steady_clock::time_point last_;
};

} // namespace mps
