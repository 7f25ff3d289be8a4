#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace mps::gnuplot {

//- A gnuplot string literal: single quotes, a quote doubled.
std::string literal(const std::string& text);

//- The terminal line every plot uses: pngcairo when gnuplot has it, png otherwise.
std::string pngTerminal(int width, int height);

//- Run gnuplot on `script` inside the script's folder (so its output names are relative).
//  Returns a reason when no plot was drawn (gnuplot missing or failing).
std::optional<std::string> run(const std::filesystem::path& script);

} // namespace mps::gnuplot
