#include "core/Application.hpp"

#include "core/Error.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"

#include <CLI/CLI.hpp>
#include <chrono>
#include <csignal>
#include <ctime>
#include <vector>

namespace mps {

namespace {
// CLI11 wants "--name" for long options; OpenFOAM users type "-name". Rewrite "-name" (more than
// one letter after a single dash, not a negative number) to "--name".
std::vector<std::string> normaliseArguments(int argc, char** argv) {
    std::vector<std::string> args;
    for (int k = 1; k < argc; ++k) {
        std::string a = argv[k];
        const bool singleDashLong =
            a.size() > 2 && a[0] == '-' && a[1] != '-' &&
            !(std::isdigit(static_cast<unsigned char>(a[1])) || a[1] == '.');
        args.push_back(singleDashLong ? "-" + a : a);
    }
    return args;
}
} // namespace

Application::Application(std::string name, std::string description)
    : name_(std::move(name)), cli_(std::make_unique<CLI::App>(std::move(description), name_)) {
    cli_->add_option("--case", options_.caseDir, "Case directory (default: current directory)")
        ->check(CLI::ExistingDirectory);
    cli_->add_flag("--dry-run", options_.dryRun,
                   "Read and check every dictionary, print the resolved settings, write nothing");
    cli_->add_option("--threads", threads_,
                     "Threads of the parallel loops (default: OMP_NUM_THREADS, else every core)")
        ->check(CLI::Range(1, 1024)); // not PositiveNumber: its message prints DBL_MAX
    cli_->set_help_flag("-h,--help", "Print this help and exit");
    cli_->footer("Long options also take one dash, as in OpenFOAM: -case DIR, -dry-run, -help.");
}

Application::~Application() = default;

CLI::App& Application::cli() {
    return *cli_;
}

int Application::run(int argc, char** argv, const std::function<void(const CaseOptions&)>& body) {
    Log::setApplication(name_);
    // A full disk's cousin, a file-size limit (ulimit -f), would kill the process with SIGXFSZ in
    // the middle of a file; ignored, the write fails with EFBIG and the writer reports it.
    std::signal(SIGXFSZ, SIG_IGN);
    auto args = normaliseArguments(argc, argv);
    std::reverse(args.begin(), args.end()); // CLI11 parses a reversed vector
    try {
        cli_->parse(args);
    } catch (const CLI::ParseError& e) {
        // -help is a success; any bad argument is bad input, exit code 1 (CLI11's own codes,
        // 105 and so on, would mean nothing to a script that checks for 1)
        return cli_->exit(e) == 0 ? 0 : 1;
    }
    try {
        const auto now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
        char stamp[32];
        std::strftime(stamp, sizeof stamp, "%Y-%m-%d %H:%M:%S", std::localtime(&now));
        if (threads_ > 0) {
            setThreadCount(threads_);
        }
        Log::info("mpsFoam suite; case {}; {}; {} thread(s){}",
                  std::filesystem::absolute(options_.caseDir).string(), stamp, threadCount(),
                  options_.dryRun ? "; dry run: nothing will be written" : "");
        body(options_);
        return 0;
    } catch (const Error& e) {
        Log::error(e.what());
        Log::error("stopped; nothing more was written");
        return 1;
    } catch (const std::exception& e) {
        Log::error(fmt::format("internal error: {}", e.what()));
        return 1;
    }
}

} // namespace mps
