#include "IoTestSupport.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"

#include <gtest/gtest.h>
#include <stdexcept>

namespace mps {
namespace {

using test::namesIn;
using test::readText;
using test::ScopedTempDir;
using test::writeText;

TEST(IoAtomicFile, CreatesNewFileAndLeavesNoTemporary) {
    ScopedTempDir dir;
    const auto target = dir / "out.txt";
    std::filesystem::path seenTmp;
    writeFileAtomically(target, [&](const std::filesystem::path& tmp) {
        seenTmp = tmp;
        writeText(tmp, "hello");
    });
    EXPECT_EQ(readText(target), "hello");
    // Same directory (so the rename is atomic) and the documented hidden prefix.
    EXPECT_EQ(seenTmp.parent_path(), dir.path());
    EXPECT_EQ(seenTmp.filename().string().rfind(atomicTemporaryPrefix(target), 0), 0u);
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, ReplacesExistingFile) {
    ScopedTempDir dir;
    const auto target = dir / "out.txt";
    writeText(target, "old contents, longer than the new ones");
    writeFileAtomically(target, [](const std::filesystem::path& tmp) { writeText(tmp, "new"); });
    EXPECT_EQ(readText(target), "new");
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, WriterThrowingMidwayKeepsOldTargetAndRemovesTemporary) {
    ScopedTempDir dir;
    const auto target = dir / "out.txt";
    writeText(target, "old");
    try {
        writeFileAtomically(target, [](const std::filesystem::path& tmp) {
            writeText(tmp, "half of the n"); // a partial file exists when the writer fails
            throw std::runtime_error("disk on fire");
        });
        FAIL() << "no exception";
    } catch (const Error& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find(target.string()), std::string::npos) << message;
        EXPECT_NE(message.find("disk on fire"), std::string::npos) << message;
    }
    EXPECT_EQ(readText(target), "old");
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"out.txt"});
}

TEST(IoAtomicFile, WriterThatCreatesNothingIsAnError) {
    ScopedTempDir dir;
    const auto target = dir / "out.txt";
    EXPECT_THROW(writeFileAtomically(target, [](const std::filesystem::path&) {}), Error);
    EXPECT_TRUE(namesIn(dir.path()).empty());
}

TEST(IoAtomicFile, MissingDirectoryIsAnErrorNamingThePath) {
    ScopedTempDir dir;
    const auto target = dir.path() / "no" / "such" / "out.txt";
    bool called = false;
    try {
        writeFileAtomically(target, [&](const std::filesystem::path&) { called = true; });
        FAIL() << "no exception";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find(target.string()), std::string::npos) << e.what();
    }
    EXPECT_FALSE(called);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "no"));
}

TEST(IoAtomicFile, TargetThatIsADirectoryFailsCleanly) {
    ScopedTempDir dir;
    const auto target = dir / "sub";
    std::filesystem::create_directory(target);
    writeText(target / "keep", "x");
    EXPECT_THROW(
        writeFileAtomically(target, [](const std::filesystem::path& tmp) { writeText(tmp, "y"); }),
        Error);
    EXPECT_EQ(readText(target / "keep"), "x");
    EXPECT_EQ(namesIn(dir.path()), std::vector<std::string>{"sub"});
}

} // namespace
} // namespace mps
