#pragma once

#include "studies/StudyDict.hpp"

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

namespace mps {

//- A swept value that the application reading its dictionary refuses.
struct RefusedValue {
    std::size_t parameter = 0; // index into StudyDict::parameters
    std::size_t value = 0;     // index into that parameter's values
    std::string message;       // the application's error, with its name
};

//- Check every swept value on its own before any run starts, so that a mistake in one value
//  does not cost the study the runs that hold it: each value is set in a temporary copy of the
//  case (outside it; removed after), and the study's mps commands up to the solver run there:
//  those before mpsFoam for real (the generator, which checks its dictionary before writing, and
//  whose particles the solver's check needs), mpsFoam with -dry-run (it reads and checks every
//  dictionary, writes nothing); without mpsFoam every mps command runs with -dry-run. Other
//  commands (scripts) and the commands after the solver (they need its results) are not run.
//  Values are checked one at a time, the other keys as the case has them: a contradiction
//  between two swept values shows only in the run that combines them.
//  Returns the first value refused, in sweep order.
std::optional<RefusedValue> findRefusedValue(const std::filesystem::path& caseDir,
                                             const std::filesystem::path& applications,
                                             const StudyDict& study);

} // namespace mps
