#pragma once

#include "kernels/Kernel.hpp"
#include "neighbourSearch/NeighbourList.hpp"
#include "operators/Discretisation.hpp"
#include "operators/Neighbourhood.hpp"

#include <vector>

namespace mps::test {

//- For tests that give an operator its radius: a discretisation with every operator at re (on
//  the lattice of spacing l0) and the neighbourhood of `list` (built for at least re). Not copied
//  or moved (the neighbourhood refers to the discretisation).
template <int Dim>
struct TestPairs {
    Discretisation<Dim> discretisation;
    Neighbourhood<Dim> pairs;

    TestPairs(const NeighbourList& list, const Kernel& kernel, double re, double l0,
              Lattice lattice = Lattice::square, const Kernel* laplacianWeight = nullptr)
        : discretisation(kernel, l0, {re / l0, re / l0, re / l0}, lattice, laplacianWeight),
          pairs(discretisation) {
        pairs.update(list);
    }
    TestPairs(const TestPairs&) = delete;
    TestPairs& operator=(const TestPairs&) = delete;

    operator const Neighbourhood<Dim>&() const { return pairs; }
};

//- The neighbour list of x within radius by brute force (every pair tested, rows in increasing
//  index order): the oracle of the neighbour search.
template <int Dim>
NeighbourList bruteForceList(const std::vector<Vector<Dim>>& x, double radius) {
    NeighbourList list;
    list.radius = radius;
    list.offsets.push_back(0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (std::size_t j = 0; j < x.size(); ++j) {
            const double r = (x[j] - x[i]).norm();
            if (j != i && r < radius) {
                list.neighbours.push_back(static_cast<Index>(j));
                list.distances.push_back(r);
            }
        }
        list.offsets.push_back(list.neighbours.size());
    }
    return list;
}

} // namespace mps::test
