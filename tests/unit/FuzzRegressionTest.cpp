// Every input the fuzzers found a bug with (tests/fuzz/crashes/<target>/, saved by
// tests/fuzz/run) is replayed here in the normal build, exactly as the fuzz target ran it
// (tests/fuzz/ReadEverything.hpp): the reader must either accept it or reject it with an
// mps::Error naming the file, never crash or throw anything else.

#include "../fuzz/ReadEverything.hpp"
#include "IoTestSupport.hpp"
#include "core/Error.hpp"

#include <algorithm>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <gtest/gtest.h>
#include <string>
#include <sys/resource.h>
#include <unistd.h>
#include <vector>

#if defined(__SANITIZE_ADDRESS__)
#define MPS_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MPS_TEST_ASAN 1
#endif
#endif
#ifdef MPS_TEST_ASAN
#include <sanitizer/lsan_interface.h>
#endif

namespace mps {
namespace {

const std::filesystem::path crashDir = std::filesystem::path(MPS_SOURCE_DIR) / "tests/fuzz/crashes";

//- The saved inputs of one fuzz target, sorted.
std::vector<std::filesystem::path> savedInputs(const std::string& target) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(crashDir / target)) {
        if (entry.is_regular_file()) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

//- libFuzzer names an input that made the process allocate too much "oom-<sha1>".
bool isOutOfMemoryInput(const std::filesystem::path& file) {
    return file.filename().string().starts_with("oom-");
}

//- Caps the address space at what the process uses now plus 2 GiB while it lives, so that an
//  input which makes VTK ask for gigabytes gets std::bad_alloc at once instead of the memory
//  (Linux overcommits; a zero-filled 14 GB buffer would slow or kill the test machine).
class AddressSpaceLimit {
public:
    AddressSpaceLimit() {
        ::getrlimit(RLIMIT_AS, &saved_);
        long pages = 0;
        if (std::FILE* statm = std::fopen("/proc/self/statm", "r")) {
            if (std::fscanf(statm, "%ld", &pages) != 1) {
                pages = 0;
            }
            std::fclose(statm);
        }
        constexpr rlim_t headroom = rlim_t{2} << 30;
        rlimit limit = saved_;
        limit.rlim_cur =
            static_cast<rlim_t>(pages) * static_cast<rlim_t>(::sysconf(_SC_PAGESIZE)) + headroom;
        if (saved_.rlim_max != RLIM_INFINITY) {
            limit.rlim_cur = std::min(limit.rlim_cur, saved_.rlim_max);
        }
        active_ = pages > 0 && ::setrlimit(RLIMIT_AS, &limit) == 0;
    }
    ~AddressSpaceLimit() {
        if (active_) {
            ::setrlimit(RLIMIT_AS, &saved_);
        }
    }
    AddressSpaceLimit(const AddressSpaceLimit&) = delete;
    AddressSpaceLimit& operator=(const AddressSpaceLimit&) = delete;

    bool active() const { return active_; }

private:
    rlimit saved_{};
    bool active_ = false;
};

//- LeakSanitizer ignores what this thread allocates while it lives (no-op without ASan).
class LeakCheckPause {
public:
    LeakCheckPause() {
#ifdef MPS_TEST_ASAN
        __lsan_disable();
#endif
    }
    ~LeakCheckPause() {
#ifdef MPS_TEST_ASAN
        __lsan_enable();
#endif
    }
    LeakCheckPause(const LeakCheckPause&) = delete;
    LeakCheckPause& operator=(const LeakCheckPause&) = delete;
};

//- Run read(file): success or an mps::Error whose message contains `name` pass; anything else
//  is a test failure naming the input.
template <class Read>
void expectReadOrError(const std::filesystem::path& file, const std::string& name, Read&& read) {
    SCOPED_TRACE(file.string());
    try {
        read(file);
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    } catch (const std::exception& e) {
        ADD_FAILURE() << "an exception other than mps::Error escaped: " << e.what();
    } catch (...) {
        ADD_FAILURE() << "a non-standard exception escaped";
    }
}

TEST(FuzzRegression, SavedDictionaryInputsAreReadOrRejectedWithAnError) {
    const auto files = savedInputs("DictionaryFuzz");
    ASSERT_FALSE(files.empty()) << "no saved inputs in " << (crashDir / "DictionaryFuzz");
    for (const auto& file : files) {
        // The fuzz target names the file "fuzz.yaml" in its errors; so does the replay.
        expectReadOrError(file, "fuzz.yaml", fuzz::readDictionaryEverywhere);
    }
}

TEST(FuzzRegression, SavedVtuInputsAreReadOrRejectedWithAnError) {
    const auto files = savedInputs("VtuReaderFuzz");
    ASSERT_FALSE(files.empty()) << "no saved inputs in " << (crashDir / "VtuReaderFuzz");
    // VTK 9.1 leaks a few hundred bytes on some corrupt files; that is VTK's, and the fuzz run
    // checks for leaks of ours (tests/fuzz/lsan.supp), so here it must not fail the test.
    const LeakCheckPause pause;
    for (const auto& file : files) {
        if (!isOutOfMemoryInput(file)) {
            expectReadOrError(file, file.string(), fuzz::readVtuParticles);
        }
    }
}

TEST(FuzzRegression, SavedVtuOutOfMemoryInputsAreRejectedWithAnError) {
#ifdef MPS_TEST_ASAN
    // AddressSanitizer reserves terabytes of address space (no limit can be set) and its
    // operator new aborts instead of throwing std::bad_alloc: these run in normal builds only.
    GTEST_SKIP() << "out-of-memory inputs are not replayed under AddressSanitizer";
#else
    for (const auto& file : savedInputs("VtuReaderFuzz")) {
        if (isOutOfMemoryInput(file)) {
            const AddressSpaceLimit limit;
            ASSERT_TRUE(limit.active()) << "cannot limit the address space for " << file;
            expectReadOrError(file, file.string(), fuzz::readVtuParticles);
        }
    }
#endif
}

// What the fixes promise beyond "no crash": the errors say what is wrong, and where.
TEST(FuzzRegression, FixedInputsGetErrorsThatSayWhatIsWrong) {
    const auto dictionaries = crashDir / "DictionaryFuzz";
    EXPECT_NE(test::errorOf([&] {
                  Dictionary::fromFile(dictionaries / "crash-aliasInsideItsAnchor-list", "d.yaml");
              }).find("d.yaml:1:4: an alias refers to a value that contains it"),
              std::string::npos);
    EXPECT_NE(test::errorOf([&] {
                  Dictionary::fromFile(dictionaries / "timeout-aliasesOfAliases", "d.yaml");
              }).find("values with aliases expanded"),
              std::string::npos);
    const auto vtu = crashDir / "VtuReaderFuzz" / "crash-0921ced60fcce1c5f0be899213e64866349dbfc1";
    EXPECT_NE(test::errorOf([&] {
                  readVtu<2>(vtu);
              }).find("field data entry 1 ('TimeValue') has no valid data type"),
              std::string::npos);
}

} // namespace
} // namespace mps
