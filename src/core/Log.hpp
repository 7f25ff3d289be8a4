#pragma once

#include <fmt/core.h>
#include <string>
#include <string_view>

namespace mps {

//- Process-wide log with the application's name as prefix on every line ("mpsFoam: ...").
//  Information goes to stdout, warnings and errors to stderr.
class Log {
public:
    static void setApplication(std::string_view name);
    static const std::string& application();

    //- Silence info() (warnings and errors still print); used by tests and -quiet.
    static void setQuiet(bool quiet);

    static void info(std::string_view message);
    static void warning(std::string_view message);
    static void error(std::string_view message);

    template <typename... Args>
    static void info(fmt::format_string<Args...> format, Args&&... args) {
        info(std::string_view(fmt::format(format, std::forward<Args>(args)...)));
    }
    template <typename... Args>
    static void warning(fmt::format_string<Args...> format, Args&&... args) {
        warning(std::string_view(fmt::format(format, std::forward<Args>(args)...)));
    }
};

} // namespace mps
