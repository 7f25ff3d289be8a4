#pragma once

#include "neighbourSearch/NeighbourList.hpp"
#include "operators/Discretisation.hpp"

#include <cstddef>

namespace mps {

//- The neighbours of a step with what the operators take from each pair (docs/numerics-
//  operators.md, "The loop"): a particle's pairs within the number-density or Laplacian radius
//  with w(r_ij), or within the gradient radius with w(r_ij)/r_ij^2 (r > 0: a pair with no
//  direction has no gradient), visited in the list row's order (increasing neighbour index, so
//  sums are deterministic).
//
//  Weights are computed as the row is walked, one pass, by the kernel's concrete class
//  (Discretisation::withKernel, chosen once a row): no virtual call a pair, no weight stored.
//  Storing them per pair at each neighbour build (one double a pair and radius, written and read
//  back), or a row at a time in a buffer, made the step slower (docs/performance.md, "Pair weights:
//  stored or computed").
//
//  Keeps references to the discretisation and to the list of the last update(), which must
//  outlive it; a copy refers to the same two.
template <int Dim>
class Neighbourhood {
public:
    enum Kind { numberDensity, laplacian, gradient };

    explicit Neighbourhood(const Discretisation<Dim>& discretisation)
        : discretisation_(&discretisation) {}

    //- The list just built.
    void update(const NeighbourList& list) { list_ = &list; }

    const NeighbourList& list() const { return *list_; }
    const Discretisation<Dim>& discretisation() const { return *discretisation_; }
    std::size_t size() const { return list_->size(); }

    //- Throws mps::Error unless the list reaches the radius of `kind` (operator `op`'s check,
    //  before its loop).
    void require(Kind kind, const char* op) const;

    //- visit(j, w(r_ij)) for particle i's neighbours within re_n, eq (3).
    template <class Visit>
    void forNumberDensityPairs(std::size_t i, Visit&& visit) const {
        forPairs<false, false>(i, discretisation_->numberDensity().re, visit);
    }
    //- visit(j, w(r_ij)) for particle i's neighbours within re_lap, eq (8); w is the
    //  higher-order Laplacian's weight where the case takes it (Discretisation::laplacianWeight).
    template <class Visit>
    void forLaplacianPairs(std::size_t i, Visit&& visit) const {
        forPairs<false, true>(i, discretisation_->laplacian().re, visit);
    }
    //- visit(j, w(r_ij) / r_ij^2) for particle i's neighbours at 0 < r < re_grad, eqs (6)-(7).
    template <class Visit>
    void forGradientPairs(std::size_t i, Visit&& visit) const {
        forPairs<true, false>(i, discretisation_->gradient().re, visit);
    }

private:
    //- The loop, on the kernel's own class (or the Laplacian's weight's, LaplacianWeight).
    template <bool OverSquare, bool LaplacianWeight, class Visit>
    void forPairs(std::size_t i, double re, Visit& visit) const {
        const auto neighbours = list_->of(i);
        const auto distances = list_->distancesOf(i);
        const auto loop = [&](const auto& kernel) {
            for (std::size_t k = 0; k < distances.size(); ++k) {
                const double r = distances[k];
                if constexpr (OverSquare) {
                    if (r > 0.0 && r < re) {
                        visit(static_cast<std::size_t>(neighbours[k]),
                              kernel.weight(r, re) / (r * r));
                    }
                } else if (r < re) {
                    visit(static_cast<std::size_t>(neighbours[k]), kernel.weight(r, re));
                }
            }
        };
        if constexpr (LaplacianWeight) {
            discretisation_->withLaplacianWeight(loop);
        } else {
            discretisation_->withKernel(loop);
        }
    }
    double radius(Kind kind) const;

    const Discretisation<Dim>* discretisation_;
    const NeighbourList* list_ = nullptr;
};

} // namespace mps
