#include "studies/Shell.hpp"

#include <cstdio>
#include <sstream>
#include <sys/wait.h>

namespace mps {

std::string shellQuoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text) {
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return out + "'";
}

std::string firstWord(const std::string& command) {
    std::istringstream in(command);
    std::string word;
    in >> word;
    return word;
}

std::string afterFirstWord(const std::string& command) {
    const std::string word = firstWord(command);
    return command.substr(command.find(word) + word.size());
}

std::string capture(const std::filesystem::path& dir, const std::string& command, int& exitCode) {
    const std::string script = "cd " + shellQuoted(dir.string()) + " && " + command + " 2>&1";
    FILE* pipe = popen(script.c_str(), "r");
    if (pipe == nullptr) {
        exitCode = -1;
        return "";
    }
    std::string out;
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) {
        out.append(buffer, n);
    }
    const int status = pclose(pipe);
    exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return out;
}

} // namespace mps
