#include "motion/SolitaryWave.hpp"

#include "core/Error.hpp"

#include <cmath>
#include <fmt/core.h>

namespace mps {

SolitaryWave::SolitaryWave(double amplitude, double depth, double crest, double gravity)
    : amplitude_(amplitude), depth_(depth), crest_(crest) {
    if (!(depth > 0 && gravity > 0)) {
        throw Error(fmt::format("solitary wave: depth {} m and gravity {} m/s^2 must be positive",
                                depth, gravity));
    }
    if (!(amplitude > 0 && amplitude <= breakingRatio * depth)) {
        throw Error(fmt::format("solitary wave: amplitude {} m must be above 0 and at most {} "
                                "D = {} m (a higher solitary wave breaks, McCowan 1894)",
                                amplitude, breakingRatio, breakingRatio * depth));
    }
    length_ = std::sqrt(4.0 * depth * depth * depth / (3.0 * amplitude));    // eq (35)
    speed_ = std::sqrt(gravity * depth) * (1.0 + amplitude / (2.0 * depth)); // eq (36)
}

double SolitaryWave::elevation(double x) const {
    const double c = std::cosh((x - crest_) / length_);
    return amplitude_ / (c * c); // eq (34) at t = 0
}

double SolitaryWave::elevationSlope(double x) const {
    return -2.0 * elevation(x) / length_ * std::tanh((x - crest_) / length_);
}

double SolitaryWave::horizontalVelocity(double x) const {
    const double eta = elevation(x);
    return speed_ * eta / (depth_ + eta); // mass flux of a permanent wave: u (D + eta) = V eta
}

double SolitaryWave::verticalVelocity(double x, double z) const {
    const double eta = elevation(x);
    const double dudx = speed_ * depth_ / ((depth_ + eta) * (depth_ + eta)) * elevationSlope(x);
    return -z * dudx; // continuity with w = 0 on the bed
}

} // namespace mps
