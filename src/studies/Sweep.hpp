#pragma once

#include "studies/StudyDict.hpp"

#include <string>
#include <utility>
#include <vector>

namespace mps {

//- One run of a study: its folder name and the (key, value) settings it applies to the case.
struct StudyRun {
    std::string name;
    std::vector<std::pair<std::string, std::string>> settings;
};

//- Every combination of the parameters' values (the first parameter varies slowest), each run
//  named from its settings: "<last key part>-<value>" joined by "_", with characters other
//  than letters, digits, '.', '+' and '-' replaced by '-' and the keys of a map value dropped
//  ("kernel-KF5_particleSpacing-0.0073", "solver-PCG-IC0" for {type: PCG, preconditioner: IC0}).
//  An error if two runs would get the same name.
std::vector<StudyRun> expandSweep(const std::vector<StudyParameter>& parameters);

} // namespace mps
