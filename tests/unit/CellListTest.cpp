#include "neighbourSearch/CellList.hpp"

#include "core/Error.hpp"
#include "neighbourSearch/Periodicity.hpp"

#include <algorithm>
#include <gtest/gtest.h>
#include <random>
#include <vector>

// CellList::neighbourRanges() on its own: the runs of slots must cover every point closer than
// the requested size (periodic images included) and visit no slot twice, for whole-radius cells
// (reach 1) and half-radius cells (reach 2), on dense, sparse and periodic grids. The
// NeighbourSearch tests check the lists built on top of it exactly; these check the candidates.

namespace {

using mps::CellList;
using mps::Index;
using mps::Periodicity;
using mps::Vector;

template <int Dim>
std::vector<Vector<Dim>> cloud(std::size_t n, double box, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, box);
    std::vector<Vector<Dim>> x(n);
    for (auto& p : x) {
        for (int d = 0; d < Dim; ++d) {
            p[d] = u(rng);
        }
    }
    return x;
}

// Returns the mean number of candidates per point, so that callers can compare reaches.
template <int Dim>
double expectRangesCoverNeighbours(const std::vector<Vector<Dim>>& x, double radius, int reach,
                                   const Periodicity& periodicity = Periodicity::none()) {
    CellList<Dim> cells(radius, 8.0, periodicity, reach);
    cells.bin(x);
    EXPECT_EQ(cells.reach(), reach);
    const auto order = cells.order();
    typename CellList<Dim>::Ranges ranges;
    std::size_t candidates = 0;
    for (std::size_t i = 0; i < x.size(); ++i) {
        const int count = cells.neighbourRanges(i, ranges);
        std::vector<Index> seen;
        for (int r = 0; r < count; ++r) {
            EXPECT_LT(ranges[r].begin, ranges[r].end) << "empty runs are dropped";
            for (std::size_t s = ranges[r].begin; s < ranges[r].end; ++s) {
                seen.push_back(order[s]);
            }
        }
        candidates += seen.size();
        std::sort(seen.begin(), seen.end());
        EXPECT_EQ(std::adjacent_find(seen.begin(), seen.end()), seen.end())
            << "point " << i << " sees a slot twice";
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (periodicity.minimumImage<Dim>(x[i], x[j]).norm() < radius) {
                EXPECT_TRUE(std::binary_search(seen.begin(), seen.end(), static_cast<Index>(j)))
                    << "reach " << reach << ": point " << i << " misses " << j;
            }
        }
    }
    return static_cast<double>(candidates) / static_cast<double>(x.size());
}

} // namespace

TEST(CellList, HalfRadiusCellsCoverTheNeighboursWithFewerCandidates2D) {
    const auto x = cloud<2>(1500, 20.0, 7);
    const double wide = expectRangesCoverNeighbours<2>(x, 1.0, 1);
    const double half = expectRangesCoverNeighbours<2>(x, 1.0, 2);
    // Areas 3^2 against 2.5^2 radii: 0.69 on a uniform cloud, up to the edges and the noise.
    EXPECT_LT(half, 0.8 * wide);
}

TEST(CellList, HalfRadiusCellsCoverTheNeighbours3D) {
    const auto x = cloud<3>(1200, 6.0, 8);
    const double wide = expectRangesCoverNeighbours<3>(x, 0.9, 1);
    const double half = expectRangesCoverNeighbours<3>(x, 0.9, 2);
    EXPECT_LT(half, 0.7 * wide); // 3^3 against 2.5^3: 0.58
}

TEST(CellList, SparseGridCoversTheNeighbours) {
    auto x = cloud<2>(400, 6.0, 9);
    x.push_back(Vector<2>(4.0e5, 1.0)); // far away: the dense grid would be too large
    for (int reach : {1, 2}) {
        CellList<2> probe(1.0, 8.0, Periodicity::none(), reach);
        probe.bin(x);
        EXPECT_FALSE(probe.isDense());
        expectRangesCoverNeighbours<2>(x, 1.0, reach);
    }
}

TEST(CellList, PeriodicAxesWrapForBothReaches) {
    // Periods of 2.2, 4.5 and 9 radii: 4, 9 and 18 half cells, around and above 2 reach + 1.
    for (double length : {2.2, 4.5, 9.0}) {
        Periodicity p;
        p.setAxis(0, 0.0, length);
        p.setAxis(1, 0.0, length);
        const auto x = cloud<2>(300, length, 10);
        for (int reach : {1, 2}) {
            expectRangesCoverNeighbours<2>(x, 1.0, reach, p);
        }
    }
}

TEST(CellList, ReachOtherThanOneOrTwoIsAnError) {
    EXPECT_THROW(CellList<2>(1.0, 8.0, Periodicity::none(), 0), mps::Error);
    EXPECT_THROW(CellList<2>(1.0, 8.0, Periodicity::none(), 3), mps::Error);
}
