#include "neighbourSearch/CellList.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>
#include <limits>
#include <numeric>
#include <string>

namespace mps {

namespace {

//- Cell order: lexicographic with the last axis slowest, the order of the dense flat index.
template <int Dim>
bool cellLess(const std::array<std::int32_t, Dim>& a, const std::array<std::int32_t, Dim>& b) {
    for (int d = Dim - 1; d >= 0; --d) {
        if (a[d] != b[d]) {
            return a[d] < b[d];
        }
    }
    return false;
}

template <int Dim>
std::string formatPoint(const Vector<Dim>& p) {
    std::string s = "(";
    for (int d = 0; d < Dim; ++d) {
        s += fmt::format("{}{}", d == 0 ? "" : ", ", p[d]);
    }
    return s + ")";
}

} // namespace

template <int Dim>
CellList<Dim>::CellList(double minCellSize, double maxCellsPerParticle,
                        const Periodicity& periodicity, int reach)
    : maxCellsPerParticle_(maxCellsPerParticle), reach_(reach),
      cellSize_(minCellSize / reach * (1.0 + sizeMargin)), periodicity_(periodicity) {
    if (reach < 1 || reach > maxReach) {
        throw Error(fmt::format("neighbour search: the cell reach must be 1 or 2, got {}", reach));
    }
    if (!(std::isfinite(minCellSize) && minCellSize > 0.0)) {
        throw Error(fmt::format("neighbour search: the cell size must be positive and finite, "
                                "got {}",
                                minCellSize));
    }
    if (!(std::isfinite(maxCellsPerParticle) && maxCellsPerParticle > 0.0)) {
        throw Error(fmt::format("neighbour search: maxCellsPerParticle must be positive and "
                                "finite, got {}",
                                maxCellsPerParticle));
    }
    for (int d = Dim; d < Periodicity::maxDim; ++d) {
        if (periodicity_.along(d)) {
            throw Error(
                fmt::format("neighbour search: axis {} is periodic in a {}D search", d, Dim));
        }
    }
    for (int d = 0; d < Dim; ++d) {
        const auto k = static_cast<std::size_t>(d);
        cellWidth_[k] = cellSize_;
        if (periodicity_.along(d)) {
            // As many whole cells of at least cellSize_ as the period holds, widened to fill it.
            const double cells = std::floor(periodicity_.length[k] / cellSize_);
            if (!(cells <= static_cast<double>(maxCellsPerAxis))) {
                throw Error(fmt::format("neighbour search: the period {} along axis {} is more "
                                        "than 2^30 cells of size {}",
                                        periodicity_.length[k], d, cellSize_));
            }
            periodicCells_[k] = static_cast<std::int32_t>(std::max(cells, 1.0));
            cellWidth_[k] = periodicity_.length[k] / periodicCells_[k];
        }
    }
}

template <int Dim>
void CellList<Dim>::checkAndBound(std::span<const Vector<Dim>> x) {
    // Bounds per block of points in parallel, then the blocks in order: the same extremes, and
    // the same (first) particles named in the errors, as one scan in index order.
    struct Bounds {
        Vector<Dim> lo = Vector<Dim>::Constant(std::numeric_limits<double>::infinity());
        Vector<Dim> hi = Vector<Dim>::Constant(-std::numeric_limits<double>::infinity());
        std::array<std::size_t, Dim> loAt{};
        std::array<std::size_t, Dim> hiAt{};
    };
    const std::size_t blocks = (x.size() + sumBlock - 1) / sumBlock;
    std::vector<Bounds> blockBounds(blocks);
    parallelForBlocks(blocks, [&](std::size_t b) {
        Bounds& bounds = blockBounds[b];
        for (std::size_t i = b * sumBlock; i < std::min(x.size(), (b + 1) * sumBlock); ++i) {
            for (int d = 0; d < Dim; ++d) {
                const double v = x[i][d];
                if (!std::isfinite(v)) {
                    throw Error(fmt::format("neighbour search: particle {} has a non-finite "
                                            "position {}; the run has blown up or the input is "
                                            "corrupt",
                                            i, formatPoint<Dim>(x[i])));
                }
                if (v < bounds.lo[d]) {
                    bounds.lo[d] = v;
                    bounds.loAt[d] = i;
                }
                if (v > bounds.hi[d]) {
                    bounds.hi[d] = v;
                    bounds.hiAt[d] = i;
                }
            }
        }
    });
    Bounds all;
    for (const Bounds& bounds : blockBounds) {
        for (int d = 0; d < Dim; ++d) {
            if (bounds.lo[d] < all.lo[d]) {
                all.lo[d] = bounds.lo[d];
                all.loAt[d] = bounds.loAt[d];
            }
            if (bounds.hi[d] > all.hi[d]) {
                all.hi[d] = bounds.hi[d];
                all.hiAt[d] = bounds.hiAt[d];
            }
        }
    }
    const Vector<Dim>& lo = all.lo;
    const Vector<Dim>& hi = all.hi;
    const std::array<std::size_t, Dim>& loAt = all.loAt;
    const std::array<std::size_t, Dim>& hiAt = all.hiAt;
    origin_ = lo;
    for (int d = 0; d < Dim; ++d) {
        const auto k = static_cast<std::size_t>(d);
        if (periodicity_.along(d)) {
            origin_[d] = periodicity_.lower[k]; // the grid is the period, whatever the spread
            axisCells_[d] = periodicCells_[k];
            continue;
        }
        const double cells = std::floor((hi[d] - lo[d]) / cellSize_) + 1.0;
        if (!(cells <= static_cast<double>(maxCellsPerAxis))) {
            throw Error(fmt::format(
                "neighbour search: particles span {} along axis {} (particle {} at {} to "
                "particle {} at {}), more than 2^30 cells of size {}; a particle has probably "
                "been flung far away (the run has blown up)",
                hi[d] - lo[d], d, loAt[d], formatPoint<Dim>(x[loAt[d]]), hiAt[d],
                formatPoint<Dim>(x[hiAt[d]]), cellSize_));
        }
        axisCells_[d] = static_cast<std::int32_t>(cells);
    }
}

template <int Dim>
std::size_t CellList<Dim>::flatIndex(const Coord& c) const {
    std::size_t flat = 0;
    for (int d = Dim - 1; d >= 0; --d) {
        flat = flat * static_cast<std::size_t>(axisCells_[d]) + static_cast<std::size_t>(c[d]);
    }
    return flat;
}

template <int Dim>
void CellList<Dim>::bin(std::span<const Vector<Dim>> x) {
    const std::size_t n = x.size();
    if (n > static_cast<std::size_t>(std::numeric_limits<Index>::max())) {
        throw Error(fmt::format("neighbour search: {} particles exceed the Index range", n));
    }
    coords_.resize(n);
    order_.resize(n);
    slotOf_.resize(n);
    sortedX_.resize(n);
    if (n == 0) {
        axisCells_ = Coord{};
        origin_ = Vector<Dim>::Zero();
        dense_ = true;
        cellStart_.assign(1, 0);
        sparseCells_.clear();
        return;
    }
    checkAndBound(x);

    parallelFor(n, [&](std::size_t i) {
        for (int d = 0; d < Dim; ++d) {
            const double cell = std::floor((x[i][d] - origin_[d]) / cellWidth_[d]);
            if (periodicity_.along(d)) {
                // The image inside the period: cells wrap (a point exactly at the period's end,
                // or rounded onto it, is in cell 0).
                const double nd = axisCells_[d];
                coords_[i][d] = static_cast<std::int32_t>(cell - nd * std::floor(cell / nd));
            } else {
                coords_[i][d] =
                    std::clamp(static_cast<std::int32_t>(cell), std::int32_t{0}, axisCells_[d] - 1);
            }
        }
    });

    double gridCells = 1.0;
    for (int d = 0; d < Dim; ++d) {
        gridCells *= static_cast<double>(axisCells_[d]);
    }
    // maxCellsPerParticle counts cells of the requested size: reach^Dim of ours each.
    const double cellsPerRequested = std::pow(static_cast<double>(reach_), Dim);
    dense_ = gridCells <= std::max(minDenseCells, maxCellsPerParticle_ * cellsPerRequested *
                                                      static_cast<double>(n));
    if (dense_) {
        sortDense(static_cast<std::size_t>(gridCells));
    } else {
        sortSparse();
    }

    // order_ is a permutation: each slot writes its own point's slotOf_.
    parallelFor(n, [&](std::size_t k) {
        const auto i = static_cast<std::size_t>(order_[k]);
        slotOf_[i] = static_cast<Index>(k);
        sortedX_[k] = x[i];
    });
}

template <int Dim>
void CellList<Dim>::sortDense(std::size_t cellCount) {
    const std::size_t n = coords_.size();
    sparseCells_.clear();
    flat_.resize(n);
    cellStart_.assign(cellCount + 1, 0);
    // Counting sort: the cells in parallel, the count and the (stable) fill in index order.
    parallelFor(n, [&](std::size_t i) { flat_[i] = flatIndex(coords_[i]); });
    for (std::size_t i = 0; i < n; ++i) {
        ++cellStart_[flat_[i] + 1];
    }
    // Exclusive prefix sum: cellStart_[c] = first slot of cell c.
    std::inclusive_scan(cellStart_.begin(), cellStart_.end(), cellStart_.begin());
    // Fill pass in increasing point index: the sort is stable. cellStart_[c] is used as the
    // cursor of cell c and ends at the start of cell c+1, so shifting by one restores it.
    for (std::size_t i = 0; i < n; ++i) {
        order_[static_cast<std::size_t>(cellStart_[flat_[i]]++)] = static_cast<Index>(i);
    }
    std::copy_backward(cellStart_.begin(), cellStart_.end() - 1, cellStart_.end());
    cellStart_[0] = 0;
}

template <int Dim>
void CellList<Dim>::sortSparse() {
    const std::size_t n = coords_.size();
    flat_.clear();
    std::iota(order_.begin(), order_.end(), Index{0});
    // Comparison sort with the point index as tie-break: same order as the stable counting sort.
    std::sort(order_.begin(), order_.end(), [this](Index a, Index b) {
        const auto& ca = coords_[static_cast<std::size_t>(a)];
        const auto& cb = coords_[static_cast<std::size_t>(b)];
        if (cellLess<Dim>(ca, cb)) {
            return true;
        }
        if (cellLess<Dim>(cb, ca)) {
            return false;
        }
        return a < b;
    });
    sparseCells_.clear();
    cellStart_.clear();
    for (std::size_t k = 0; k < n; ++k) {
        const auto& c = coords_[static_cast<std::size_t>(order_[k])];
        if (k == 0 || c != sparseCells_.back()) {
            sparseCells_.push_back(c);
            cellStart_.push_back(static_cast<Index>(k));
        }
    }
    cellStart_.push_back(static_cast<Index>(n));
}

template <int Dim>
int CellList<Dim>::adjacentCells(int d, std::int32_t c,
                                 std::array<std::int32_t, maxRowCells>& out) const {
    const std::int32_t n = axisCells_[d];
    int count = 0;
    if (!periodicity_.along(d)) {
        for (std::int32_t cd = std::max(c - reach_, 0); cd <= std::min(c + reach_, n - 1); ++cd) {
            out[static_cast<std::size_t>(count++)] = cd;
        }
        return count;
    }
    if (n < 2 * reach_ + 1) { // c-reach and c+reach would meet: each cell once
        for (std::int32_t cd = 0; cd < n; ++cd) {
            out[static_cast<std::size_t>(count++)] = cd;
        }
        return count;
    }
    for (std::int32_t cd = c - reach_; cd <= c + reach_; ++cd) {
        out[static_cast<std::size_t>(count++)] = (cd + n) % n;
    }
    return count;
}

template <int Dim>
int CellList<Dim>::axis0Spans(std::int32_t c,
                              std::array<std::array<std::int32_t, 2>, 2>& out) const {
    const std::int32_t n = axisCells_[0];
    const std::int32_t lo = c - reach_;
    const std::int32_t hi = c + reach_;
    if (!periodicity_.along(0)) {
        out[0] = {std::max(lo, 0), std::min(hi, n - 1)};
        return 1;
    }
    if (n <= 2 * reach_ + 1) {
        out[0] = {0, n - 1};
        return 1;
    }
    if (lo < 0) { // wraps below 0: [0, hi] and the end of the period
        out[0] = {0, hi};
        out[1] = {lo + n, n - 1};
        return 2;
    }
    if (hi >= n) { // wraps past the end: the start of the period and [lo, n - 1]
        out[0] = {0, hi - n};
        out[1] = {lo, n - 1};
        return 2;
    }
    out[0] = {lo, hi};
    return 1;
}

template <int Dim>
int CellList<Dim>::denseRanges(const Coord& c, Ranges& out) const {
    // The general path below, specialised: rows are strides of the flat index, no wrapping.
    const auto lo = [&](int d) { return std::max(c[d] - reach_, 0); };
    const auto hi = [&](int d) { return std::min(c[d] + reach_, axisCells_[d] - 1); };
    const auto n0 = static_cast<std::size_t>(axisCells_[0]);
    const auto first0 = static_cast<std::size_t>(lo(0));
    const auto last0 = static_cast<std::size_t>(hi(0));
    int count = 0;
    const auto addRow = [&](std::size_t rowStart) {
        const auto begin = static_cast<std::size_t>(cellStart_[rowStart + first0]);
        const auto end = static_cast<std::size_t>(cellStart_[rowStart + last0 + 1]);
        if (begin < end) {
            out[static_cast<std::size_t>(count++)] = {begin, end};
        }
    };
    if constexpr (Dim == 2) {
        for (std::int32_t c1 = lo(1); c1 <= hi(1); ++c1) {
            addRow(static_cast<std::size_t>(c1) * n0);
        }
    } else {
        const auto n1 = static_cast<std::size_t>(axisCells_[1]);
        for (std::int32_t c2 = lo(2); c2 <= hi(2); ++c2) {
            for (std::int32_t c1 = lo(1); c1 <= hi(1); ++c1) {
                addRow((static_cast<std::size_t>(c2) * n1 + static_cast<std::size_t>(c1)) * n0);
            }
        }
    }
    return count;
}

template <int Dim>
int CellList<Dim>::neighbourRanges(std::size_t i, Ranges& out) const {
    const Coord& c = coords_[i];
    if (dense_ && !periodicity_.any()) {
        return denseRanges(c, out);
    }
    std::array<std::array<std::int32_t, maxRowCells>, Dim> around{};
    std::array<int, Dim> aroundCount{};
    int rows = 1;
    for (int d = 1; d < Dim; ++d) {
        aroundCount[d] = adjacentCells(d, c[d], around[d]);
        rows *= aroundCount[d];
    }
    std::array<std::array<std::int32_t, 2>, 2> spans{};
    const int spanCount = axis0Spans(c[0], spans);
    int count = 0;
    // Rows of cells along axis 0, visited with the last axis slowest so that, without periodic
    // axes, the runs come out in increasing slot order.
    for (int row = 0; row < rows; ++row) {
        Coord first = c;
        int code = row;
        for (int d = 1; d < Dim; ++d) {
            first[d] = around[d][static_cast<std::size_t>(code % aroundCount[d])];
            code /= aroundCount[d];
        }
        for (int s = 0; s < spanCount; ++s) {
            Coord last = first;
            first[0] = spans[static_cast<std::size_t>(s)][0];
            last[0] = spans[static_cast<std::size_t>(s)][1];
            Range r;
            if (dense_) {
                r.begin = static_cast<std::size_t>(cellStart_[flatIndex(first)]);
                r.end = static_cast<std::size_t>(cellStart_[flatIndex(last) + 1]);
            } else {
                const auto lo = std::lower_bound(sparseCells_.begin(), sparseCells_.end(), first,
                                                 cellLess<Dim>);
                const auto hi = std::upper_bound(lo, sparseCells_.end(), last, cellLess<Dim>);
                r.begin = static_cast<std::size_t>(
                    cellStart_[static_cast<std::size_t>(lo - sparseCells_.begin())]);
                r.end = static_cast<std::size_t>(
                    cellStart_[static_cast<std::size_t>(hi - sparseCells_.begin())]);
            }
            if (r.begin < r.end) {
                out[static_cast<std::size_t>(count++)] = r;
            }
        }
    }
    if (periodicity_.any()) {
        // Wrapped rows and runs come out of order; the runs are disjoint, so sorting them by
        // their start gives increasing slots again (and sorted neighbour rows, the common path).
        std::sort(out.begin(), out.begin() + count,
                  [](const Range& a, const Range& b) { return a.begin < b.begin; });
    }
    return count;
}

template class CellList<2>;
template class CellList<3>;

} // namespace mps
