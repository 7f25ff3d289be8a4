// libFuzzer target: arbitrary bytes as a .vtu particle file read with readVtu<2>.
//
// A malformed file may be rejected only with an mps::Error naming it: any other exception
// escapes to std::terminate and any sanitizer finding aborts, and libFuzzer reports both as a
// crash. VTK itself is not instrumented (Debian's build), so coverage guidance comes from libmps
// only, and its own loads and stores are unchecked (AddressSanitizer's allocator still catches
// its double and invalid frees).

#include "FuzzInput.hpp"
#include "ReadEverything.hpp"
#include "core/Log.hpp"

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vtkLogger.h>
#include <vtkOutputWindow.h>

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    // readVtu observes the reader's errors itself; what VTK's objects without an observer print
    // (the XML parser's and the decompressors' own complaints, through the output window and
    // vtkLogger) would only flood the fuzzer's output.
    vtkOutputWindow::GetInstance()->SetDisplayModeToNever();
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
    mps::Log::setQuiet(true);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    // Compressed files are left out: VTK 9.1 sizes its block tables and block buffers from the
    // counts in a compression header before it reads them (vtkXMLDataParser), so a corrupt count
    // makes it allocate gigabytes, which AddressSanitizer reports as out-of-memory on nearly
    // every run. That is VTK's to fix (the inputs are in tests/fuzz/crashes/VtuReaderFuzz/oom-*;
    // readVtu turns the std::bad_alloc of a release build into an mps::Error). Returning -1
    // keeps such inputs out of the corpus.
    if (std::string_view(reinterpret_cast<const char*>(data), size).find("compressor") !=
        std::string_view::npos) {
        return -1;
    }
    try {
        mps::fuzz::readVtuParticles(mps::fuzz::writeInputFile(data, size, "particles.vtu"));
    } catch (const mps::Error&) {
        // A rejected file: the expected outcome for most inputs.
    }
    return 0;
}
