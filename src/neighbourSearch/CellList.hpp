#pragma once

#include "core/Types.hpp"
#include "neighbourSearch/Periodicity.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace mps {

//- Points binned into square (cubic) cells over their bounding box and sorted by cell.
//
//  Cells are ordered lexicographically with axis 0 varying fastest (flat id = c0 + n0*(c1 +
//  n1*c2)), and the sort is a stable counting sort, so within a cell points keep increasing
//  index. The cells are 1/reach of the requested size (reach 1 or 2), so points closer than that
//  size are at most `reach` cells apart along each axis. Because axis 0 is fastest, the 2 reach
//  + 1 cells (c0-reach .. c0+reach) of one row are adjacent in the sorted order: the (2 reach +
//  1)^Dim neighbouring cells of a point are (2 reach + 1)^(Dim-1) contiguous runs of sorted
//  slots, which is what neighbourRanges() returns. Half-size cells (reach 2) cover 2.5^Dim
//  radius^Dim around a point instead of 3^Dim: in 2D a third fewer candidates for the
//  neighbour search.
//
//  Grid storage: dense (one start offset per cell of the bounding grid) while the grid has at
//  most max(minDenseCells, maxCellsPerParticle * reach^Dim * N) cells; otherwise (points very
//  spread out, e.g. one particle flung far from the rest) sparse: only occupied cells are stored,
//  sorted in the same order, and found by binary search. Memory is then O(N) whatever the spread,
//  the cell order is identical, and the neighbour lookup costs a log factor more.
//
//  Cell size is the requested minimum over reach times (1 + sizeMargin): with cells at least that
//  large, two points whose rounded distance is below the minimum can never have cell coordinates
//  reach + 1 apart,
//  despite the rounding of (x - min)/size, as long as an axis has at most maxCellsPerAxis cells
//  (relative error 2 eps * 2^30 = 4.7e-7 < sizeMargin). Wider spreads throw mps::Error, as do
//  non-finite positions.
//
//  Along a periodic axis (Periodicity) the grid is the period [lower, lower + length) cut into
//  n = floor(length / size) equal cells (each at least the requested size), and cells wrap: the
//  neighbours of cell n-1 include cell 0. A point outside the period is binned with its image
//  inside it. Each row of 2 reach + 1 cells along axis 0 is then one run of sorted slots, or two
//  when it wraps; with fewer than 2 reach + 1 cells along a periodic axis each cell is visited
//  once.
template <int Dim>
class CellList {
    static_assert(Dim == 2 || Dim == 3, "CellList is instantiated for 2D and 3D");

public:
    using Coord = std::array<std::int32_t, Dim>;

    //- A run [begin, end) of sorted slots.
    struct Range {
        std::size_t begin = 0;
        std::size_t end = 0;
    };
    static constexpr int maxReach = 2;
    static constexpr int maxRowCells = 2 * maxReach + 1;
    // (2 reach + 1)^(Dim-1) rows of cells, each one run or, wrapping around a periodic axis 0, two.
    static constexpr int maxRanges = 2 * (Dim == 2 ? maxRowCells : maxRowCells * maxRowCells);
    using Ranges = std::array<Range, maxRanges>;

    static constexpr double sizeMargin = 1e-6;
    static constexpr std::int64_t maxCellsPerAxis = std::int64_t{1} << 30;
    static constexpr double minDenseCells = 65536.0; // 256 kB of offsets: never worth avoiding

    //- Cells are at least minCellSize / reach wide (minCellSize > 0, finite; reach 1 or 2), so
    //  that neighbourRanges() covers every point closer than minCellSize; periodic axes wrap.
    explicit CellList(double minCellSize, double maxCellsPerParticle = 8.0,
                      const Periodicity& periodicity = Periodicity::none(), int reach = 1);

    //- Bin and sort the points x (replaces the previous binning; buffers keep their capacity).
    void bin(std::span<const Vector<Dim>> x);

    std::size_t size() const { return order_.size(); }
    double cellSize() const { return cellSize_; }
    //- How many cells away along an axis neighbourRanges() looks.
    int reach() const { return reach_; }
    bool isDense() const { return dense_; }
    //- Cells along each axis of the bounding grid (zeros before the first non-empty bin).
    const Coord& axisCells() const { return axisCells_; }
    //- Stored cells: every cell of the grid when dense, occupied ones when sparse.
    std::size_t storedCells() const { return cellStart_.empty() ? 0 : cellStart_.size() - 1; }
    //- Cell width along axis d: cellSize(), or the period over its cells along a periodic axis.
    double cellWidth(int d) const { return cellWidth_[static_cast<std::size_t>(d)]; }
    const Periodicity& periodicity() const { return periodicity_; }
    //- Lower corner of the grid (the bounding box minimum; the period's start along a periodic
    //  axis).
    const Vector<Dim>& origin() const { return origin_; }

    //- order()[slot] = point index, sorted by cell (the permutation for ParticleSet::reorder).
    std::span<const Index> order() const { return order_; }
    //- slotOf()[i] = position of point i in order() (the inverse permutation).
    std::span<const Index> slotOf() const { return slotOf_; }
    //- Positions copied into sorted order, so that scanning a cell reads contiguous memory.
    std::span<const Vector<Dim>> sortedPositions() const { return sortedX_; }
    //- Integer cell coordinates of point i.
    const Coord& cellOf(std::size_t i) const { return coords_[i]; }

    //- Runs of sorted slots covering the (2 reach + 1)^Dim cells around point i (each cell once),
    //  in increasing slot order; returns how many of out[] were filled (empty runs are dropped).
    int neighbourRanges(std::size_t i, Ranges& out) const;

private:
    void checkAndBound(std::span<const Vector<Dim>> x);
    void sortDense(std::size_t cellCount);
    void sortSparse();
    std::size_t flatIndex(const Coord& c) const;
    //- neighbourRanges() on a dense grid without periodic axes (the common case).
    int denseRanges(const Coord& c, Ranges& out) const;
    //- The cells c-reach .. c+reach along axis d >= 1 that exist (clipped, or wrapped when
    //  periodic, each once), in increasing order when not periodic; returns their count.
    int adjacentCells(int d, std::int32_t c, std::array<std::int32_t, maxRowCells>& out) const;
    //- The spans [first, last] of cells along axis 0 around c: one, or two when a periodic axis
    //  wraps; returns their count.
    int axis0Spans(std::int32_t c, std::array<std::array<std::int32_t, 2>, 2>& out) const;

    double maxCellsPerParticle_;
    int reach_;
    double cellSize_;
    Periodicity periodicity_;
    std::array<double, Dim> cellWidth_{};
    std::array<std::int32_t, Dim> periodicCells_{}; // cells along each periodic axis
    bool dense_ = true;
    Vector<Dim> origin_ = Vector<Dim>::Zero();
    Coord axisCells_{};
    std::vector<Coord> coords_;        // per point
    std::vector<std::size_t> flat_;    // per point, dense mode only
    std::vector<Index> cellStart_;     // per stored cell + 1: first slot of each cell
    std::vector<Coord> sparseCells_;   // occupied cells in order, sparse mode only
    std::vector<Index> order_;         // slot -> point
    std::vector<Index> slotOf_;        // point -> slot
    std::vector<Vector<Dim>> sortedX_; // per slot
};

} // namespace mps
