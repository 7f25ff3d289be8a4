#include "operators/ReferenceDensity.hpp"

#include "core/Error.hpp"

#include <array>
#include <cmath>
#include <fmt/core.h>

namespace mps {

template <int Dim>
ReferenceDensity<Dim> referenceDensity(const Kernel& kernel, double re, double l0) {
    if (!(re > 0.0 && l0 > 0.0)) {
        throw Error(fmt::format("reference density: re = {} and l0 = {} must be positive", re, l0));
    }
    const int m = static_cast<int>(std::ceil(re / l0));
    // Odometer over the offsets k in [-m, m]^Dim; the lattice neighbour is at l0 k.
    std::array<int, Dim> k;
    k.fill(-m);
    double sumW = 0.0;
    double sumWr2 = 0.0;
    while (true) {
        int k2 = 0;
        for (int d = 0; d < Dim; ++d) {
            k2 += k[d] * k[d];
        }
        const double r = l0 * std::sqrt(static_cast<double>(k2));
        if (k2 > 0 && r < re) {
            const double w = kernel.weight(r, re);
            sumW += w;           // eq (4), lattice sum
            sumWr2 += w * r * r; // eq (5) numerator
        }
        int d = 0;
        while (d < Dim && k[d] == m) {
            k[d++] = -m;
        }
        if (d == Dim) {
            break;
        }
        ++k[d];
    }
    if (!(sumW > 0.0)) {
        throw Error(fmt::format("reference density: effective radius {} = {} l0 reaches no lattice "
                                "neighbour (kernel {})",
                                re, re / l0, kernel.name()));
    }
    return {sumW, sumWr2 / sumW};
}

template ReferenceDensity<2> referenceDensity<2>(const Kernel&, double, double);
template ReferenceDensity<3> referenceDensity<3>(const Kernel&, double, double);

} // namespace mps
