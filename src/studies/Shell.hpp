#pragma once

#include <filesystem>
#include <string>

namespace mps {

//- 'text' for /bin/sh, whatever it holds.
std::string shellQuoted(const std::string& text);

//- The first word of a command line (its program).
std::string firstWord(const std::string& command);

//- What follows the first word, as written (" -threads 2 -time 0.5"; empty after a lone word).
std::string afterFirstWord(const std::string& command);

//- Output of a command run by /bin/sh in `dir` (stdout and stderr together), and its exit code
//  (-1 when it could not be started or did not exit).
std::string capture(const std::filesystem::path& dir, const std::string& command, int& exitCode);

} // namespace mps
