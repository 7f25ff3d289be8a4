#pragma once

#include "core/Types.hpp"

#include <Eigen/Core>
#include <functional>

namespace mps {

//- A block of cells of the global particle lattice: cell c (integer multi-index, relative to the
//  lattice origin) has its particle at origin + (c + 0.5) * spacing. Fluid, walls and dummies
//  all sit on this one lattice, so particles of different blocks never overlap or leave gaps.
template <int Dim>
struct LatticeBox {
    using Cell = Eigen::Matrix<long, Dim, 1>;

    Cell lower; // first cell, inclusive
    Cell upper; // last cell, exclusive

    long count() const {
        long n = 1;
        for (int d = 0; d < Dim; ++d) {
            n *= std::max(0L, upper[d] - lower[d]);
        }
        return n;
    }

    //- Visit every cell in lexicographic order, last axis slowest... first axis fastest.
    void forEach(const std::function<void(const Cell&)>& visit) const {
        if (count() == 0) {
            return;
        }
        Cell c = lower;
        while (true) {
            visit(c);
            int d = 0;
            while (d < Dim) {
                if (++c[d] < upper[d]) {
                    break;
                }
                c[d] = lower[d];
                ++d;
            }
            if (d == Dim) {
                return;
            }
        }
    }
};

} // namespace mps
