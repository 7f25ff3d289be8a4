#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/NeighbourList.hpp"
#include "neighbourSearch/Periodicity.hpp"

namespace mps {

//- x_j - x_i of a neighbour pair, measured as the neighbour list measured its distances: the
//  minimum image across periodic axes (Periodicity::displacement). Periodic is a compile-time
//  choice so that a loop over pairs of a non-periodic case computes exactly x_j - x_i, with no
//  test per pair.
template <int Dim, bool Periodic>
struct PairDisplacement {
    const Periodicity* periodicity;

    Vector<Dim> operator()(const Vector<Dim>& xi, const Vector<Dim>& xj) const {
        return periodicity->template displacement<Periodic, Dim>(xi, xj);
    }
};

//- Call body(displacement) once, with the PairDisplacement that fits the list: the choice is made
//  here, outside the caller's loop over pairs, and the loop is compiled once for each case.
//    withPairDisplacement<Dim>(list, [&](const auto& delta) {
//        ... for each pair (i, j): const Vector<Dim> rij = delta(x[i], x[j]); ...
//    });
template <int Dim, class Body>
void withPairDisplacement(const NeighbourList& list, Body&& body) {
    if (list.periodicity.any()) {
        body(PairDisplacement<Dim, true>{&list.periodicity});
    } else {
        body(PairDisplacement<Dim, false>{&list.periodicity});
    }
}

} // namespace mps
