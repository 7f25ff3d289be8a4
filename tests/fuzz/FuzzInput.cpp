#include "FuzzInput.hpp"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <unistd.h>

namespace mps::fuzz {

namespace {

//- /tmp/mpsFuzz.<pid>, removed when the process exits normally (after a crash it stays, holding
//  the input that crashed, which libFuzzer also saves as crash-<sha1>).
class ProcessTempDir {
public:
    ProcessTempDir()
        : path_(std::filesystem::temp_directory_path() /
                ("mpsFuzz." + std::to_string(::getpid()))) {
        std::filesystem::create_directories(path_);
    }
    ~ProcessTempDir() {
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    ProcessTempDir(const ProcessTempDir&) = delete;
    ProcessTempDir& operator=(const ProcessTempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

} // namespace

std::filesystem::path writeInputFile(const std::uint8_t* data, std::size_t size,
                                     const std::string& fileName) {
    static const ProcessTempDir dir;
    const auto file = dir.path() / fileName;
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
        // The harness failed, not the reader: stop rather than fuzz a stale file.
        std::fprintf(stderr, "fuzz: cannot write %s\n", file.c_str());
        std::abort();
    }
    return file;
}

} // namespace mps::fuzz
