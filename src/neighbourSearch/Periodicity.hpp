#pragma once

#include "core/Types.hpp"

#include <array>
#include <cmath>
#include <string>

namespace mps {

//- The periodic axes of a domain: along a periodic axis a, space repeats with period length[a]
//  and positions are kept in [lower[a], lower[a] + length[a]).
//
//  Pair displacements follow the minimum-image convention (Allen & Tildesley, Computer
//  Simulation of Liquids, 1987, section 1.5.2): of the images of x_j, the one nearest x_i. It is
//  unique for every pair closer than half a period, which is why a period must be at least two
//  search radii (NeighbourSearch refuses shorter ones).
//
//  Not a template on the dimension, so that NeighbourList (which carries it: the distances it
//  holds were measured with it) stays one type for 2D and 3D.
struct Periodicity {
    static constexpr int maxDim = 3;

    std::array<bool, maxDim> periodic{};
    std::array<double, maxDim> lower{};
    std::array<double, maxDim> length{};

    //- No periodic axis (the default).
    static Periodicity none() { return {}; }

    //- Make axis d periodic over [lower, lower + length); throws Error unless length > 0 and
    //  both are finite.
    void setAxis(int d, double lowerBound, double periodLength);

    bool any() const { return periodic[0] || periodic[1] || periodic[2]; }
    bool along(int d) const { return periodic[static_cast<std::size_t>(d)]; }

    //- "x [0, 0.1)", "none": for messages and the log.
    std::string describe(int dim) const;

    //- The displacement x_to - x_from, the minimum image along the periodic axes. With
    //  Periodic = false it is x_to - x_from, exactly; with Periodic = true and no periodic axis
    //  it is that too, at the cost of a test per axis. Callers in hot loops choose Periodic once
    //  outside the loop (withPairDisplacement in neighbourSearch/PairDisplacement.hpp).
    template <bool Periodic, int Dim>
    Vector<Dim> displacement(const Vector<Dim>& from, const Vector<Dim>& to) const {
        Vector<Dim> d = to - from;
        if constexpr (Periodic) {
            for (int a = 0; a < Dim; ++a) {
                const auto k = static_cast<std::size_t>(a);
                if (periodic[k]) {
                    // Minimum image (Allen & Tildesley 1987, section 1.5.2): d - L round(d / L).
                    d[a] -= length[k] * std::round(d[a] / length[k]);
                }
            }
        }
        return d;
    }

    //- The minimum-image displacement whatever the axes (for code outside hot loops).
    template <int Dim>
    Vector<Dim> minimumImage(const Vector<Dim>& from, const Vector<Dim>& to) const {
        return displacement<true, Dim>(from, to);
    }

    //- x brought into [lower, lower + length) along each periodic axis (unchanged elsewhere).
    template <int Dim>
    void wrap(Vector<Dim>& x) const {
        for (int a = 0; a < Dim; ++a) {
            const auto k = static_cast<std::size_t>(a);
            if (periodic[k]) {
                x[a] = wrapped(x[a], lower[k], length[k]);
            }
        }
    }

    //- v brought into [lo, lo + length): v - length floor((v - lo) / length), with the result
    //  of rounding that lands exactly on lo + length taken back to lo.
    static double wrapped(double v, double lo, double periodLength);
};

} // namespace mps
