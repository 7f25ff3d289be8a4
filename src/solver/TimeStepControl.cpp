#include "solver/TimeStepControl.hpp"

#include <algorithm>
#include <limits>

namespace mps {

TimeStepControl::TimeStepControl(const ControlDict& control, double spacing, double diffusionScale)
    : control_(control), spacing_(spacing), diffusionScale_(diffusionScale) {}

double TimeStepControl::next(double previousDt, double maxSpeed, double maxViscosity) const {
    return limit(previousDt * control_.maxDeltaTGrowth, maxSpeed, maxViscosity);
}

double TimeStepControl::limit(double dt, double maxSpeed, double maxViscosity) const {
    if (!control_.adjustTimeStep) {
        return control_.deltaT;
    }
    if (maxSpeed > 0.0) {
        dt = std::min(dt, control_.maxCo * spacing_ / maxSpeed); // eq (32)
    }
    if (maxViscosity > 0.0) {
        // explicit diffusion: dt <= lambda0 / (2 d nu), with a safety factor
        dt = std::min(dt, control_.maxDiffusionNumber * diffusionScale_ / maxViscosity);
    }
    if (control_.maxDeltaT > 0.0) {
        dt = std::min(dt, control_.maxDeltaT);
    }
    return dt;
}

double TimeStepControl::landOn(double time, double dt, double targetTime) {
    const double remaining = targetTime - time;
    // Tolerance: a remainder within 1e-6 dt of one step is that step (round-off of sums of dt).
    if (remaining <= dt * (1.0 + 1e-6)) {
        return remaining;
    }
    if (remaining < 2.0 * dt) {
        return 0.5 * remaining;
    }
    return dt;
}

} // namespace mps
