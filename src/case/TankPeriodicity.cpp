#include "case/TankPeriodicity.hpp"

#include <cmath>
#include <fmt/core.h>
#include <string>
#include <vector>

namespace mps {

namespace {

// A period must match the lattice to this fraction of a spacing (as the tank does).
constexpr double latticeTolerance = 1e-6;

} // namespace

template <int Dim>
Periodicity readTankPeriodicity(const Dictionary& tank, double spacing, double largestRadius,
                                const std::string& spacingAt) {
    Periodicity periodicity;
    if (!tank.found("periodic")) {
        return periodicity;
    }
    const auto axes = tank.get<std::vector<std::string>>("periodic");
    if (axes.empty()) {
        return periodicity;
    }
    static constexpr std::array<const char*, 3> names{"x", "y", "z"};
    const std::string accepted = Dim == 2 ? "x, y" : "x, y, z";
    const Vector<Dim> min = tank.get<Vector<Dim>>("min");
    const Vector<Dim> max = tank.get<Vector<Dim>>("max");
    for (const auto& axis : axes) {
        int d = 0;
        while (d < Dim && axis != names[static_cast<std::size_t>(d)]) {
            ++d;
        }
        if (d == Dim) {
            tank.fail("periodic", fmt::format("unknown axis '{}': the periodic axes are a list of "
                                              "{} (e.g. 'periodic: [x]')",
                                              axis, accepted));
        }
        if (periodicity.along(d)) {
            tank.fail("periodic", fmt::format("axis '{}' is listed twice", axis));
        }
        // A period is the tank's extent: either corner may be what is wrong, so both are named.
        const auto failPeriod = [&](const std::string& message) {
            tank.fail("periodic", fmt::format("{}\n  with 'tank.min' at {} and 'tank.max' at {}",
                                              message, tank.location("min"), tank.location("max")));
        };
        const double length = max[d] - min[d];
        const double cells = length / spacing;
        const double whole = std::round(cells);
        if (!(whole >= 1.0) || std::abs(cells - whole) > latticeTolerance * std::max(1.0, whole)) {
            failPeriod(fmt::format(
                "the period along {} is the tank's extent max - min = {} "
                "m, {:.6g} particle spacings ({} m); it must be a whole "
                "number so that the lattice continues across the seam{}",
                axis, length, cells, spacing,
                spacingAt.empty() ? std::string()
                                  : fmt::format("\n  with 'particleSpacing' at {}", spacingAt)));
        }
        const double period =
            whole * spacing; // exactly the lattice's, whatever max - min's rounding
        if (period < 2.0 * largestRadius) {
            failPeriod(fmt::format("the period along {} (max - min = {} m) is shorter than "
                                   "two of the largest effective radius ({} m, "
                                   "system/mpsSchemes.yaml): a pair of particles would be "
                                   "neighbours through two images; make the tank at least "
                                   "{} m long",
                                   axis, length, largestRadius, 2.0 * largestRadius));
        }
        periodicity.setAxis(d, min[d], period);
    }
    return periodicity;
}

template <int Dim>
Periodicity readCasePeriodicity(const std::filesystem::path& caseDir, double spacing,
                                double largestRadius, const std::string& spacingAt) {
    const std::string name = "system/generateParticlesDict.yaml";
    if (!Dictionary::exists(caseDir / name, name)) {
        return Periodicity::none();
    }
    const auto dict = Dictionary::fromFile(caseDir / name, name);
    return readTankPeriodicity<Dim>(dict.subDictOrEmpty("tank"), spacing, largestRadius, spacingAt);
}

template Periodicity readTankPeriodicity<2>(const Dictionary&, double, double, const std::string&);
template Periodicity readTankPeriodicity<3>(const Dictionary&, double, double, const std::string&);
template Periodicity readCasePeriodicity<2>(const std::filesystem::path&, double, double,
                                            const std::string&);
template Periodicity readCasePeriodicity<3>(const std::filesystem::path&, double, double,
                                            const std::string&);

} // namespace mps
