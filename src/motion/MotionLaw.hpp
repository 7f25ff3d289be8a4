#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "core/Types.hpp"

#include <filesystem>
#include <memory>
#include <string>

namespace mps {

//- What a motion law may know about the case.
struct MotionContext {
    std::filesystem::path caseDir; // tables are read relative to it
    double gravity = 9.81;         // |g| [m/s^2]
    double particleSpacing = 0.0;  // l0 [m]
};

//- A prescribed rigid translation of a body (constant/dynamicMotion.yaml, docs/motion.md).
//  Family "motion law"; each law registers itself from its own file.
//
//  A law gives the displacement from the body's position at t = 0 as a function of time, so a
//  step moves the body by displacement(t + dt) - displacement(t): the position never drifts
//  from the law, and a restart at any written time continues on it exactly.
template <int Dim>
class MotionLaw {
public:
    static constexpr const char* familyName = "motion law";
    using Registry = mps::Registry<MotionLaw, const Dictionary&, const MotionContext&>;

    virtual ~MotionLaw() = default;

    //- Displacement at time t from the position at t = 0 [m].
    virtual Vector<Dim> displacement(double t) const = 0;
    //- Velocity at time t [m/s]: the derivative of displacement.
    virtual Vector<Dim> velocity(double t) const = 0;
    //- One line for the log ("scottRussell: depth 0.21 m, stops at t = 1.13 s").
    virtual std::string describe() const = 0;
};

} // namespace mps
