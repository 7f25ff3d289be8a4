#pragma once

#include <stdexcept>
#include <string>

namespace mps {

//- Thrown for any user-facing error (bad input, missing file, failed run). The message is complete
//  and ready to print after the application's prefix; applications catch it in main, print it and
//  exit non-zero.
class Error : public std::runtime_error {
public:
    explicit Error(const std::string& message) : std::runtime_error(message) {}
};

} // namespace mps
