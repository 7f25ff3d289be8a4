// libFuzzer target: arbitrary bytes as a YAML dictionary file.
//
// The bytes are read with Dictionary::fromFile, then every key with each typed reader a solver
// uses (ReadEverything.hpp). A file may be rejected only with an mps::Error (which carries
// file:line:col): any other exception escapes to std::terminate and any sanitizer finding
// aborts, and libFuzzer reports both as a crash.

#include "FuzzInput.hpp"
#include "ReadEverything.hpp"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        mps::fuzz::readDictionaryEverywhere(mps::fuzz::writeInputFile(data, size, "fuzz.yaml"));
    } catch (const mps::Error&) {
        // A rejected file: the expected outcome for most inputs.
    }
    return 0;
}
