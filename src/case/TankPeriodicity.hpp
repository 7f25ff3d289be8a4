#pragma once

#include "core/Dictionary.hpp"
#include "neighbourSearch/Periodicity.hpp"

#include <filesystem>
#include <string>

namespace mps {

//- The periodic axes of a case: `tank.periodic` of system/generateParticlesDict.yaml, a list of
//  axis names (`periodic: [x]`). Each named axis repeats over the tank's extent [min, max): the
//  generator puts no wall or dummy particle at its ends, the solver's neighbour search and
//  operators see across it (minimum image). One place for both applications, so that the
//  particles and the solver can never disagree on the period.
//
//  The last (vertical) axis may be periodic too: then the tank has no bed and no top (a fluid
//  that fills a periodic domain, as the Taylor-Green vortex; the generator refuses `openTop:
//  true` with it).
//
//  Checked, each at its key: an axis name that is not one of x, y (z in 3D), or is repeated; a
//  period that is not a whole number of particle spacings (the lattice must continue across the
//  seam) or is shorter than two of the largest effective radius (a pair would meet through two
//  images). Without the key (or with an empty list) nothing is periodic and tank.min/max are not
//  read.
//  spacingAt: where the spacing is written (MpsSchemes::particleSpacingAt), named with a period
//  that is not whole spacings.
template <int Dim>
Periodicity readTankPeriodicity(const Dictionary& tank, double spacing, double largestRadius,
                                const std::string& spacingAt = "");

//- The case's periodicity for the solver: read from system/generateParticlesDict.yaml as above,
//  none when the case has no such file or its tank has no `periodic`. Only tank.periodic (and,
//  when present, tank.min/max) are read; the generator checks the rest of the file.
template <int Dim>
Periodicity readCasePeriodicity(const std::filesystem::path& caseDir, double spacing,
                                double largestRadius, const std::string& spacingAt = "");

} // namespace mps
