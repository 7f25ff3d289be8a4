#include "core/Log.hpp"

#include <cstdio>
#include <mutex>

namespace mps {

namespace {
struct LogState {
    std::string application = "mps";
    bool quiet = false;
    std::mutex mutex;
};

LogState& state() {
    static LogState s;
    return s;
}

void printPrefixed(std::FILE* stream, std::string_view tag, std::string_view message) {
    auto& s = state();
    std::lock_guard lock(s.mutex);
    // Each line of a multi-line message gets the prefix so that grep on a log finds all of it.
    std::size_t start = 0;
    while (start <= message.size()) {
        auto end = message.find('\n', start);
        if (end == std::string_view::npos) {
            end = message.size();
        }
        fmt::print(stream, "{}: {}{}\n", s.application, tag, message.substr(start, end - start));
        if (end == message.size()) {
            break;
        }
        start = end + 1;
    }
    std::fflush(stream);
}
} // namespace

void Log::setApplication(std::string_view name) {
    state().application = std::string(name);
}
const std::string& Log::application() {
    return state().application;
}
void Log::setQuiet(bool quiet) {
    state().quiet = quiet;
}

void Log::info(std::string_view message) {
    if (!state().quiet) {
        printPrefixed(stdout, "", message);
    }
}
void Log::warning(std::string_view message) {
    printPrefixed(stderr, "warning: ", message);
}
void Log::error(std::string_view message) {
    printPrefixed(stderr, "error: ", message);
}

} // namespace mps
