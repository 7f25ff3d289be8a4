#pragma once

#include "case/ControlDict.hpp"
#include "particles/ParticleSet.hpp"

#include <optional>
#include <string>

namespace mps {

//- Decides after each step whether the run has broken down (the seed's Table 2 "successful
//  simulation time" ends at the first failure). Checks: non-finite position, velocity or
//  pressure; fluid speed above a limit; a particle outside the domain box; fluid number density
//  above maxNumberDensityRatio n0 (particles piled onto each other).
template <int Dim>
class BlowUpDetector {
public:
    //- The domain box is the initial bounds of all particles widened by domainMargin times their
    //  size on every side; the default speed limit is 10 sqrt(2 |g| H), H the initial fluid height
    //  (five times the dam-break front speed 2 sqrt(g H) of Ritter's solution).
    BlowUpDetector(const ControlDict::BlowUp& settings, const ParticleSet<Dim>& initial, double g,
                   double n0);

    //- The reason of failure, or nothing when the state is sound.
    std::optional<std::string> check(const ParticleSet<Dim>& set) const;

    double maxVelocity() const { return maxVelocity_; }

private:
    Vector<Dim> lower_;
    Vector<Dim> upper_;
    double maxVelocity_;
    double maxDensity_;
};

} // namespace mps
