#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

namespace mps::fuzz {

//- Write one fuzz input to a file of this process's own (the readers under test take a path,
//  not bytes) and return the path. The same file is rewritten for every input; it is named
//  after the process id so that libFuzzer's -jobs/-fork workers never share one.
std::filesystem::path writeInputFile(const std::uint8_t* data, std::size_t size,
                                     const std::string& fileName);

} // namespace mps::fuzz
