#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/CellList.hpp"
#include "neighbourSearch/NeighbourList.hpp"

#include <array>
#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace mps {

//- Fixed-radius neighbour search: a cell list (cells of half the search radius) and CSR lists.
//
//  Inclusion rule: j != i is a neighbour of i iff d2 < radius*radius, where d2 is the sum over
//  axes 0, 1(, 2) in that order of (x_j - x_i)_d^2 in double precision; the stored distance is
//  sqrt(d2). That is r < radius (strict: every kernel is zero at r >= r_e, so pairs at exactly
//  the radius contribute nothing and are left out). Coincident points (r = 0) are distinct
//  particles and are neighbours of each other. The rule is symmetric to the last bit, so the
//  lists are: j in row i iff i in row j, with the same distance. Rows are in increasing index.
//
//  Periodic axes (Periodicity): a pair's displacement is the minimum image, and cells wrap
//  (CellList), so a particle near the end of a period finds those near its start. A period must
//  be at least two radii, so that no pair has two images within the radius. Without periodic
//  axes the passes over pairs are the same code as before periodicity existed (a template
//  parameter, chosen once per build()).
//
//  Errors (mps::Error): a non-finite position; particles spread over more than 2^30 cells along
//  an axis; a period shorter than two radii. Spread-out clouds below that limit switch to a sparse
//  grid (see CellList) and stay exact; a warning is logged the first time.
template <int Dim>
class NeighbourSearch {
public:
    //- Cells are half the radius wide (times 1 + CellList::sizeMargin; reach 2): a particle's
    //  candidates cover 2.5 radii square instead of 3 (in 2D 60 instead of 86 at re = 3.1 l0),
    //  for 5 index lookups a row instead of 3. maxCellsPerParticle bounds the memory of the
    //  dense grid (see CellList).
    explicit NeighbourSearch(double radius, double maxCellsPerParticle = 8.0,
                             const Periodicity& periodicity = Periodicity::none());
    NeighbourSearch(double radius, const Periodicity& periodicity)
        : NeighbourSearch(radius, 8.0, periodicity) {}

    double radius() const { return radius_; }

    //- For point sets that are sparse by nature (a free surface: a curve in 2D), where the
    //  sparse grid is expected and the "a particle may have left the domain" warning is wrong.
    void expectSpreadPoints() { warnedSparse_ = true; }
    const Periodicity& periodicity() const { return cells_.periodicity(); }

    //- Cell list + CSR list for positions x. Fills `list` in place: its vectors keep their
    //  capacity, so steps with an unchanged particle count do not reallocate (the pair storage
    //  grows with 1/16 slack when needed).
    void build(std::span<const Vector<Dim>> x, NeighbourList& list);

    //- The permutation that sorts the points by cell (cells in lexicographic order, axis 0
    //  fastest; stable within a cell), for ParticleSet::reorder (new[i] = old[order[i]]).
    //  Computed from x (a binning pass, no neighbour lists).
    std::vector<Index> cellOrder(std::span<const Vector<Dim>> x);

    //- The cell list of the last build() or cellOrder() (for diagnostics and tests).
    const CellList<Dim>& cells() const { return cells_; }

private:
    //- Which candidates of a row were accepted, by position in the row's runs of slots: set by
    //  the count pass so that the fill pass computes distances only for the neighbours (about
    //  half the candidates). Rows with more candidates than bits are filled by a full rescan.
    struct AcceptMask {
        static constexpr int words = 2;
        static constexpr std::size_t bits = 64 * words;
        std::array<std::uint64_t, words> word{};
        bool complete = false;
    };

    template <bool Periodic>
    std::size_t countRow(std::size_t i, double radius2, AcceptMask& mask) const;
    template <bool Periodic>
    void fillRow(std::size_t i, double radius2, const AcceptMask& mask, NeighbourList& list) const;
    template <bool Periodic>
    void buildRows(NeighbourList& list);

    double radius_;
    CellList<Dim> cells_;
    std::vector<AcceptMask> masks_; // per particle, between the two passes of build()
    bool warnedSparse_ = false;
};

} // namespace mps
