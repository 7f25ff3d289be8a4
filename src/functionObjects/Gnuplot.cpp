#include "functionObjects/Gnuplot.hpp"

#include <cstdlib>
#include <fmt/core.h>

namespace mps::gnuplot {

std::string literal(const std::string& text) {
    std::string out = "'";
    for (const char c : text) {
        out += c == '\'' ? std::string("''") : std::string(1, c);
    }
    return out + "'";
}

std::string pngTerminal(int width, int height) {
    return fmt::format("if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {{ set terminal pngcairo "
                       "size {0},{1} noenhanced }} else {{ set terminal png size {0},{1} "
                       "noenhanced }}",
                       width, height);
}

std::optional<std::string> run(const std::filesystem::path& script) {
    std::string folder = "'";
    for (const char c : script.parent_path().string()) {
        folder += c == '\'' ? std::string("'\\''") : std::string(1, c); // for /bin/sh
    }
    folder += "'";
    const std::string command = "cd " + folder +
                                " && command -v gnuplot > /dev/null 2>&1 && gnuplot " +
                                script.filename().string() + " > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0) {
        return "gnuplot is missing or failed (Debian package gnuplot-nox); the script is " +
               script.string();
    }
    return std::nullopt;
}

} // namespace mps::gnuplot
