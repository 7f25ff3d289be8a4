#include "neighbourSearch/Periodicity.hpp"

#include "core/Error.hpp"

#include <fmt/core.h>

namespace mps {

void Periodicity::setAxis(int d, double lowerBound, double periodLength) {
    if (d < 0 || d >= maxDim) {
        throw Error(fmt::format("periodicity: axis {} is not one of 0 .. {}", d, maxDim - 1));
    }
    if (!(std::isfinite(lowerBound) && std::isfinite(periodLength) && periodLength > 0.0)) {
        throw Error(fmt::format("periodicity: axis {} needs a finite lower bound and a positive "
                                "finite period, got lower {} and period {}",
                                d, lowerBound, periodLength));
    }
    const auto k = static_cast<std::size_t>(d);
    periodic[k] = true;
    lower[k] = lowerBound;
    length[k] = periodLength;
}

std::string Periodicity::describe(int dim) const {
    static constexpr const char* axisNames = "xyz";
    std::string s;
    for (int d = 0; d < dim && d < maxDim; ++d) {
        const auto k = static_cast<std::size_t>(d);
        if (periodic[k]) {
            s += fmt::format("{}{} [{:.10g}, {:.10g})", s.empty() ? "" : ", ", axisNames[k],
                             lower[k], lower[k] + length[k]);
        }
    }
    return s.empty() ? "none" : s;
}

double Periodicity::wrapped(double v, double lo, double periodLength) {
    if (v >= lo && v < lo + periodLength) {
        return v; // already inside: untouched, so wrapping never perturbs a particle that stayed
    }
    const double w = v - periodLength * std::floor((v - lo) / periodLength);
    // Rounding can land a value just below lo on lo + length exactly (that is lo's image), or a
    // value just above lo + length a rounding error below lo.
    return (w >= lo + periodLength || w < lo) ? lo : w;
}

} // namespace mps
