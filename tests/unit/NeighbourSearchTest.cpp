#include "neighbourSearch/NeighbourSearch.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

// Every comparison with the brute-force oracle is exact (EXPECT_EQ on doubles): the oracle
// applies the documented rule (d2 = sum over axes in order of the squared component
// differences, neighbour iff d2 < radius^2, distance sqrt(d2)) with the same IEEE operations,
// so any difference is a bug, not rounding.

namespace {

using mps::Index;
using mps::NeighbourList;
using mps::NeighbourSearch;
using mps::Vector;

template <int Dim>
using Points = std::vector<Vector<Dim>>;

template <int Dim>
struct Rows {
    std::vector<std::vector<Index>> ids;
    std::vector<std::vector<double>> distances;
};

// O(N^2) oracle: every ordered pair, no cells.
template <int Dim>
Rows<Dim> bruteForce(const Points<Dim>& x, double radius) {
    Rows<Dim> rows;
    rows.ids.resize(x.size());
    rows.distances.resize(x.size());
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (std::size_t j = 0; j < x.size(); ++j) {
            if (i == j) {
                continue;
            }
            double d2 = 0.0;
            for (int d = 0; d < Dim; ++d) {
                const double delta = x[j][d] - x[i][d];
                d2 += delta * delta;
            }
            if (d2 < radius * radius) {
                rows.ids[i].push_back(static_cast<Index>(j));
                rows.distances[i].push_back(std::sqrt(d2));
            }
        }
    }
    return rows;
}

// Structure of the CSR list, then exact rows against the oracle, then symmetry.
template <int Dim>
void expectMatchesBruteForce(const NeighbourList& list, const Points<Dim>& x, double radius) {
    const Rows<Dim> expected = bruteForce<Dim>(x, radius);
    ASSERT_EQ(list.offsets.size(), x.size() + 1);
    ASSERT_EQ(list.size(), x.size());
    EXPECT_EQ(list.radius, radius);
    EXPECT_EQ(list.offsets[0], 0u);
    ASSERT_EQ(list.neighbours.size(), list.offsets.back());
    ASSERT_EQ(list.distances.size(), list.offsets.back());
    for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_LE(list.offsets[i], list.offsets[i + 1]);
        const auto ids = list.of(i);
        const auto dist = list.distancesOf(i);
        ASSERT_EQ(std::vector<Index>(ids.begin(), ids.end()), expected.ids[i]) << "row " << i;
        ASSERT_EQ(std::vector<double>(dist.begin(), dist.end()), expected.distances[i])
            << "row " << i;
    }
    for (std::size_t i = 0; i < x.size(); ++i) {
        for (std::size_t a = 0; a < list.of(i).size(); ++a) {
            const auto j = static_cast<std::size_t>(list.of(i)[a]);
            const auto back = list.of(j);
            const auto it = std::find(back.begin(), back.end(), static_cast<Index>(i));
            ASSERT_NE(it, back.end()) << i << " -> " << j << " is not mutual";
            EXPECT_EQ(list.distancesOf(j)[static_cast<std::size_t>(it - back.begin())],
                      list.distancesOf(i)[a]);
        }
    }
}

template <int Dim>
Points<Dim> randomCloud(std::size_t n, double box, unsigned seed,
                        const Vector<Dim>& shift = Vector<Dim>::Zero()) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(0.0, box);
    Points<Dim> x(n);
    for (auto& p : x) {
        for (int d = 0; d < Dim; ++d) {
            p[d] = u(rng) + shift[d];
        }
    }
    return x;
}

// Square/cubic lattice of side^Dim points, spacing h, from origin, axis 0 fastest.
template <int Dim>
Points<Dim> lattice(int side, double h, const Vector<Dim>& origin) {
    Points<Dim> x;
    const int count = Dim == 2 ? side * side : side * side * side;
    for (int k = 0; k < count; ++k) {
        Vector<Dim> p;
        int code = k;
        for (int d = 0; d < Dim; ++d) {
            p[d] = origin[d] + (code % side) * h;
            code /= side;
        }
        x.push_back(p);
    }
    return x;
}

template <int Dim>
NeighbourList buildList(const Points<Dim>& x, double radius, double maxCellsPerParticle = 8.0) {
    NeighbourSearch<Dim> search(radius, maxCellsPerParticle);
    NeighbourList list;
    search.build(x, list);
    return list;
}

template <int Dim>
void expectSameList(const NeighbourList& a, const NeighbourList& b) {
    EXPECT_EQ(a.radius, b.radius);
    EXPECT_EQ(a.offsets, b.offsets);
    EXPECT_EQ(a.neighbours, b.neighbours);
    EXPECT_EQ(a.distances, b.distances);
}

template <int Dim>
std::string errorOf(const Points<Dim>& x, double radius) {
    NeighbourSearch<Dim> search(radius);
    NeighbourList list;
    try {
        search.build(x, list);
    } catch (const mps::Error& e) {
        return e.what();
    }
    return "";
}

} // namespace

// ---- random clouds ------------------------------------------------------------------------

TEST(NeighbourSearch, RandomCloud2DMatchesBruteForce) {
    for (unsigned seed : {1u, 2u, 3u, 4u}) {
        SCOPED_TRACE(seed);
        // 500 points in 10x10: ~16 neighbours each at radius 1, ~63 at radius 2 (rows longer
        // than the insertion-sort limit of 32 take the other sort path).
        const auto x = randomCloud<2>(500, 10.0, seed, Vector<2>(-3.7, 12.1));
        for (double radius : {1.0, 0.37, 2.0}) {
            expectMatchesBruteForce<2>(buildList<2>(x, radius), x, radius);
        }
    }
}

TEST(NeighbourSearch, RandomCloud3DMatchesBruteForce) {
    for (unsigned seed : {11u, 12u, 13u}) {
        SCOPED_TRACE(seed);
        // 600 points in 5^3 with radius 1: ~20 neighbours each.
        const auto x = randomCloud<3>(600, 5.0, seed, Vector<3>(0.3, -8.0, 100.0));
        for (double radius : {1.0, 0.61}) {
            expectMatchesBruteForce<3>(buildList<3>(x, radius), x, radius);
        }
    }
}

// ---- lattices: distances exactly equal to the radius ---------------------------------------

TEST(NeighbourSearch, LatticeAtRadiusSpacingHasNoNeighbours2D) {
    // Spacing = radius = 1 with dyadic coordinates: nearest distances are exactly 1.0 and are
    // excluded by the strict rule; diagonals are sqrt(2) > 1.
    const auto x = lattice<2>(10, 1.0, Vector<2>(-2.5, 4.0));
    const auto list = buildList<2>(x, 1.0);
    EXPECT_EQ(list.pairCount(), 0u);
    expectMatchesBruteForce<2>(list, x, 1.0);
}

TEST(NeighbourSearch, LatticeAtHalfRadiusSpacing2D) {
    // Spacing 0.5, radius 1 (exact in binary): interior particles have the 4 axis neighbours at
    // 0.5 and the 4 diagonal ones at sqrt(0.5); the 4 at exactly 1.0 are excluded.
    const int side = 9;
    const auto x = lattice<2>(side, 0.5, Vector<2>(-1.0, 2.5));
    const auto list = buildList<2>(x, 1.0);
    expectMatchesBruteForce<2>(list, x, 1.0);
    const int centre = 4 + side * 4;
    const auto ids = list.of(static_cast<std::size_t>(centre));
    const std::vector<Index> expectedIds{centre - side - 1, centre - side,    centre - side + 1,
                                         centre - 1,        centre + 1,       centre + side - 1,
                                         centre + side,     centre + side + 1};
    EXPECT_EQ(std::vector<Index>(ids.begin(), ids.end()), expectedIds);
    const double diag = std::sqrt(0.5);
    const std::vector<double> expectedDist{diag, 0.5, diag, 0.5, 0.5, diag, 0.5, diag};
    const auto dist = list.distancesOf(static_cast<std::size_t>(centre));
    EXPECT_EQ(std::vector<double>(dist.begin(), dist.end()), expectedDist);
    // Corner particle 0: (1,0), (0,1), (1,1) only.
    EXPECT_EQ(list.of(0).size(), 3u);
}

TEST(NeighbourSearch, LatticeAtHalfRadiusSpacing3D) {
    // Spacing 0.5, radius 1: interior particles have 6 at 0.5, 12 at sqrt(0.5), 8 at sqrt(0.75)
    // = 26; the 6 at exactly 1.0 are excluded.
    const int side = 5;
    const auto x = lattice<3>(side, 0.5, Vector<3>(1.0, -2.0, 0.25));
    const auto list = buildList<3>(x, 1.0);
    expectMatchesBruteForce<3>(list, x, 1.0);
    const std::size_t centre = 2 + side * 2 + side * side * 2;
    EXPECT_EQ(list.of(centre).size(), 26u);
    const auto spacingLattice = lattice<3>(side, 1.0, Vector<3>(1.0, -2.0, 0.25));
    EXPECT_EQ(buildList<3>(spacingLattice, 1.0).pairCount(), 0u);
}

TEST(NeighbourSearch, NonDyadicLatticesMatchBruteForce) {
    // Spacings radius and radius/2 with radius 0.3 are not exact in binary: pairs at "exactly"
    // the radius land either side of it by rounding; the list must decide them as the rule does.
    for (double spacing : {0.3, 0.15}) {
        const auto x2 = lattice<2>(12, spacing, Vector<2>(0.1, 0.7));
        expectMatchesBruteForce<2>(buildList<2>(x2, 0.3), x2, 0.3);
        const auto x3 = lattice<3>(6, spacing, Vector<3>(0.1, 0.7, -0.3));
        expectMatchesBruteForce<3>(buildList<3>(x3, 0.3), x3, 0.3);
    }
}

// ---- points on cell borders ----------------------------------------------------------------

TEST(NeighbourSearch, PointsOnCellBorders) {
    // Lattice spacing = cell size (and half of it) from the bounding-box corner, so every point
    // sits on a cell border up to one rounding of (x - origin)/size.
    const double radius = 0.7;
    const double cell = NeighbourSearch<2>(radius).cells().cellSize();
    ASSERT_GE(cell * NeighbourSearch<2>(radius).cells().reach(), radius);
    for (double spacing : {cell, cell / 2}) {
        const auto x2 = lattice<2>(14, spacing, Vector<2>(3.0, -1.0));
        expectMatchesBruteForce<2>(buildList<2>(x2, radius), x2, radius);
        const auto x3 = lattice<3>(7, spacing, Vector<3>(3.0, -1.0, 0.5));
        expectMatchesBruteForce<3>(buildList<3>(x3, radius), x3, radius);
        // Searching with the cell size itself as radius: spacing-apart pairs are at the radius.
        expectMatchesBruteForce<2>(buildList<2>(x2, cell), x2, cell);
    }
}

// ---- empty cells, sparse grids -------------------------------------------------------------

TEST(NeighbourSearch, ClusteredCloudWithEmptyCells) {
    // Three clusters 20 radii apart: most cells of the grid are empty.
    Points<2> x2;
    Points<3> x3;
    const std::vector<double> centres{0.0, 20.0, 40.0};
    unsigned seed = 100;
    for (double c : centres) {
        for (const auto& p : randomCloud<2>(80, 3.0, seed++, Vector<2>(c, 2 * c))) {
            x2.push_back(p);
        }
        for (const auto& p : randomCloud<3>(80, 2.0, seed++, Vector<3>(c, 0.0, c))) {
            x3.push_back(p);
        }
    }
    NeighbourSearch<2> search2(1.0);
    NeighbourList list2;
    search2.build(x2, list2);
    EXPECT_TRUE(search2.cells().isDense());
    EXPECT_GT(search2.cells().storedCells(), 1000u); // ~44 x 84 grid for ~30 occupied cells
    expectMatchesBruteForce<2>(list2, x2, 1.0);

    NeighbourSearch<3> search3(1.0);
    NeighbourList list3;
    search3.build(x3, list3);
    EXPECT_TRUE(search3.cells().isDense());
    expectMatchesBruteForce<3>(list3, x3, 1.0);
}

TEST(NeighbourSearch, SpreadCloudUsesSparseGridAndAgreesWithDense) {
    // 200 points plus a close pair 1000 radii away: 1e6 grid cells > max(65536, 8 N), so the
    // sparse grid is used; allowing 1e4 cells per particle forces the dense grid on the same
    // points. Both must give the oracle's lists and the same cell order.
    auto x = randomCloud<2>(200, 6.0, 7);
    x.push_back(Vector<2>(1000.0, 1000.0));
    x.push_back(Vector<2>(1000.5, 999.8));
    x.insert(x.begin() + 50, Vector<2>(1000.2, 1000.3)); // far point mid-array: order matters

    NeighbourSearch<2> sparse(1.0);
    NeighbourList sparseList;
    sparse.build(x, sparseList);
    EXPECT_FALSE(sparse.cells().isDense());
    expectMatchesBruteForce<2>(sparseList, x, 1.0);
    EXPECT_EQ(sparseList.of(50).size(), 2u);

    NeighbourSearch<2> dense(1.0, 1e4);
    NeighbourList denseList;
    dense.build(x, denseList);
    EXPECT_TRUE(dense.cells().isDense());
    expectSameList<2>(sparseList, denseList);
    EXPECT_EQ(sparse.cellOrder(x), dense.cellOrder(x));

    auto y = randomCloud<3>(300, 3.0, 8);
    y.push_back(Vector<3>(100.0, 100.0, 100.0));
    y.push_back(Vector<3>(100.0, 100.9, 100.0));
    NeighbourSearch<3> sparse3(1.0);
    NeighbourList sparseList3;
    sparse3.build(y, sparseList3);
    EXPECT_FALSE(sparse3.cells().isDense());
    expectMatchesBruteForce<3>(sparseList3, y, 1.0);
    NeighbourSearch<3> dense3(1.0, 1e4);
    NeighbourList denseList3;
    dense3.build(y, denseList3);
    EXPECT_TRUE(dense3.cells().isDense());
    expectSameList<3>(sparseList3, denseList3);
    EXPECT_EQ(sparse3.cellOrder(y), dense3.cellOrder(y));
}

TEST(NeighbourSearch, LoneParticleFlungFarAway) {
    // 1e8 radii away: a dense grid would need 1e16 cells; the sparse one stores ~40.
    auto x = randomCloud<2>(100, 4.0, 9);
    x.push_back(Vector<2>(1.0e8, -3.0e7));
    NeighbourSearch<2> search(1.0);
    NeighbourList list;
    search.build(x, list);
    EXPECT_FALSE(search.cells().isDense());
    EXPECT_LE(search.cells().storedCells(), x.size());
    expectMatchesBruteForce<2>(list, x, 1.0);
    EXPECT_TRUE(list.of(100).empty());
}

// ---- small and degenerate sets -------------------------------------------------------------

TEST(NeighbourSearch, NoParticles) {
    NeighbourSearch<2> search(1.0);
    NeighbourList list;
    search.build(Points<2>{}, list);
    EXPECT_EQ(list.offsets, std::vector<std::size_t>{0});
    EXPECT_EQ(list.size(), 0u);
    EXPECT_EQ(list.pairCount(), 0u);
    EXPECT_TRUE(search.cellOrder(Points<2>{}).empty());
    NeighbourSearch<3> search3(1.0);
    search3.build(Points<3>{}, list);
    EXPECT_EQ(list.offsets, std::vector<std::size_t>{0});
}

TEST(NeighbourSearch, OneParticle) {
    const auto list = buildList<3>(Points<3>{Vector<3>(1.0, 2.0, 3.0)}, 0.5);
    EXPECT_EQ(list.offsets, (std::vector<std::size_t>{0, 0}));
    EXPECT_TRUE(list.neighbours.empty());
    NeighbourSearch<2> search(0.5);
    EXPECT_EQ(search.cellOrder(Points<2>{Vector<2>(4.0, 5.0)}), std::vector<Index>{0});
}

TEST(NeighbourSearch, TwoParticles) {
    // 3-4-5 triangle: distance exactly 5 (all values exact in binary).
    const Points<2> x{Vector<2>(1.0, 1.0), Vector<2>(4.0, 5.0)};
    const auto inside = buildList<2>(x, 5.5);
    EXPECT_EQ(inside.offsets, (std::vector<std::size_t>{0, 1, 2}));
    EXPECT_EQ(inside.neighbours, (std::vector<Index>{1, 0}));
    EXPECT_EQ(inside.distances, (std::vector<double>{5.0, 5.0}));
    EXPECT_EQ(buildList<2>(x, 5.0).pairCount(), 0u); // r == radius: excluded
    EXPECT_EQ(buildList<2>(x, 4.0).pairCount(), 0u);
    const Points<3> y{Vector<3>(0.0, 0.0, 0.0), Vector<3>(2.0, 3.0, 6.0)}; // distance 7
    EXPECT_EQ(buildList<3>(y, 7.0).pairCount(), 0u);
    EXPECT_EQ(buildList<3>(y, std::nextafter(7.0, 8.0)).distances, (std::vector<double>{7.0, 7.0}));
}

TEST(NeighbourSearch, AllParticlesInOneCell) {
    // Box of 0.4 radius: every pair is within the radius (diagonal 0.57), one occupied cell.
    const auto x = randomCloud<2>(60, 0.4, 21);
    NeighbourSearch<2> search(1.0);
    NeighbourList list;
    search.build(x, list);
    EXPECT_EQ(search.cells().storedCells(), 1u);
    expectMatchesBruteForce<2>(list, x, 1.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
        ASSERT_EQ(list.of(i).size(), x.size() - 1);
    }
    const auto y = randomCloud<3>(40, 0.5, 22);
    const auto list3 = buildList<3>(y, 1.0);
    EXPECT_EQ(list3.pairCount(), y.size() * (y.size() - 1));
    expectMatchesBruteForce<3>(list3, y, 1.0);
}

TEST(NeighbourSearch, CrowdedRowsBeyondTheAcceptMaskMatchBruteForce) {
    // A crowded patch (about 600 candidates a row, more than the count pass's 128 mask bits:
    // those rows are filled by the rescan) next to a sparse one (about 30: the mask path), and a
    // 3D crowd.
    auto x = randomCloud<2>(400, 2.0, 23);
    for (const auto& p : randomCloud<2>(200, 6.0, 24, Vector<2>(1.5, 0.0))) {
        x.push_back(p);
    }
    const auto list = buildList<2>(x, 1.0);
    expectMatchesBruteForce<2>(list, x, 1.0);
    EXPECT_GT(list.of(0).size(), 128u);
    const auto y = randomCloud<3>(300, 1.5, 25);
    expectMatchesBruteForce<3>(buildList<3>(y, 1.0), y, 1.0);
}

TEST(NeighbourSearch, CoincidentPointsAreNeighboursAtZeroDistance) {
    Points<2> x{Vector<2>(1.0, 1.0), Vector<2>(3.0, 1.0), Vector<2>(1.0, 1.0), Vector<2>(1.5, 1.0),
                Vector<2>(1.0, 1.0)};
    const auto list = buildList<2>(x, 1.0);
    expectMatchesBruteForce<2>(list, x, 1.0);
    EXPECT_EQ(std::vector<Index>(list.of(0).begin(), list.of(0).end()),
              (std::vector<Index>{2, 3, 4}));
    EXPECT_EQ(std::vector<double>(list.distancesOf(0).begin(), list.distancesOf(0).end()),
              (std::vector<double>{0.0, 0.5, 0.0}));
    EXPECT_TRUE(list.of(1).empty());
    // All points identical (zero-size bounding box).
    const Points<3> same(7, Vector<3>(-2.0, 0.5, 9.0));
    const auto list3 = buildList<3>(same, 0.1);
    EXPECT_EQ(list3.pairCount(), 42u);
    expectMatchesBruteForce<3>(list3, same, 0.1);
}

// ---- errors --------------------------------------------------------------------------------

TEST(NeighbourSearch, NonFinitePositionIsAnError) {
    auto x = randomCloud<2>(10, 2.0, 3);
    x[3][1] = std::numeric_limits<double>::quiet_NaN();
    const std::string nanMessage = errorOf<2>(x, 1.0);
    EXPECT_NE(nanMessage.find("particle 3 has a non-finite position"), std::string::npos)
        << nanMessage;
    auto y = randomCloud<3>(10, 2.0, 3);
    y[7][0] = -std::numeric_limits<double>::infinity();
    EXPECT_NE(errorOf<3>(y, 1.0).find("particle 7"), std::string::npos);
    NeighbourSearch<3> search(1.0);
    EXPECT_THROW(search.cellOrder(y), mps::Error);
}

// The bounds are found per block of points on the threads: with several blocks and two threads
// the error still names the lowest bad particle, and the spread error the first extreme one.
TEST(NeighbourSearch, ErrorsNameTheFirstParticleOnTwoThreads) {
    const int threads = mps::threadCount();
    mps::setThreadCount(2);
    auto x = randomCloud<2>(20000, 50.0, 5);
    x[15000][0] = std::numeric_limits<double>::quiet_NaN();
    x[9000][1] = std::numeric_limits<double>::infinity();
    x[12000][1] = std::numeric_limits<double>::quiet_NaN();
    const std::string nanMessage = errorOf<2>(x, 1.0);
    auto far = randomCloud<2>(20000, 50.0, 6);
    far[17000] = Vector<2>(0.0, 1.0e10);
    far[11000] = Vector<2>(0.0, 1.0e10); // the same extreme: the first is named
    const std::string spreadMessage = errorOf<2>(far, 1.0);
    mps::setThreadCount(threads);
    EXPECT_NE(nanMessage.find("particle 9000 has a non-finite position"), std::string::npos)
        << nanMessage;
    EXPECT_NE(spreadMessage.find("particle 11000"), std::string::npos) << spreadMessage;
}

TEST(NeighbourSearch, SpreadBeyondTwoToThirtyCellsIsAnError) {
    auto x = randomCloud<2>(10, 2.0, 4);
    x[5] = Vector<2>(0.0, 1.0e10); // 1e10 radii along axis 1
    const std::string message = errorOf<2>(x, 1.0);
    EXPECT_NE(message.find("along axis 1"), std::string::npos) << message;
    EXPECT_NE(message.find("particle 5"), std::string::npos) << message;
}

TEST(NeighbourSearch, InvalidRadiusIsAnError) {
    EXPECT_THROW(NeighbourSearch<2>(0.0), mps::Error);
    EXPECT_THROW(NeighbourSearch<2>(-1.0), mps::Error);
    EXPECT_THROW(NeighbourSearch<3>(std::numeric_limits<double>::quiet_NaN()), mps::Error);
    EXPECT_THROW(NeighbourSearch<3>(std::numeric_limits<double>::infinity()), mps::Error);
    EXPECT_THROW(NeighbourSearch<2>(1.0e-200), mps::Error); // radius^2 underflows to 0
    EXPECT_THROW(NeighbourSearch<2>(1.0e200), mps::Error);  // radius^2 overflows
    EXPECT_THROW(NeighbourSearch<2>(1.0, 0.0), mps::Error);
}

// ---- cell order ----------------------------------------------------------------------------

namespace {

// Cell coordinates computed here from the cell size and the bounding box, not from CellList.
template <int Dim>
std::array<long, Dim> cellKey(const Vector<Dim>& p, const Vector<Dim>& lo, double size) {
    std::array<long, Dim> key{};
    for (int d = 0; d < Dim; ++d) {
        key[Dim - 1 - d] = static_cast<long>(std::floor((p[d] - lo[d]) / size)); // last axis first
    }
    return key;
}

template <int Dim>
void checkCellOrder(const Points<Dim>& x, double radius) {
    NeighbourSearch<Dim> search(radius);
    const std::vector<Index> order = search.cellOrder(x);

    std::vector<Index> sortedOrder = order;
    std::sort(sortedOrder.begin(), sortedOrder.end());
    std::vector<Index> identity(x.size());
    std::iota(identity.begin(), identity.end(), Index{0});
    ASSERT_EQ(sortedOrder, identity) << "not a permutation";

    Vector<Dim> lo = x[0];
    for (const auto& p : x) {
        lo = lo.cwiseMin(p);
    }
    const double size = search.cells().cellSize();
    Points<Dim> y; // new[i] = old[order[i]]
    for (Index k : order) {
        y.push_back(x[static_cast<std::size_t>(k)]);
    }
    // Keys non-decreasing => each cell contiguous and cells in increasing order; equal keys
    // keep increasing original index (stable).
    for (std::size_t i = 1; i < y.size(); ++i) {
        const auto a = cellKey<Dim>(y[i - 1], lo, size);
        const auto b = cellKey<Dim>(y[i], lo, size);
        ASSERT_TRUE(a < b || (a == b && order[i - 1] < order[i])) << "slot " << i;
    }
    // Sorting sorted points is the identity, and their lists still match the oracle.
    EXPECT_EQ(search.cellOrder(y), identity);
    NeighbourList list;
    search.build(y, list);
    expectMatchesBruteForce<Dim>(list, y, radius);
    // cellOrder after build equals the order of that build.
    EXPECT_EQ(std::vector<Index>(search.cells().order().begin(), search.cells().order().end()),
              identity);
}

} // namespace

TEST(NeighbourSearchCellOrder, SortsByCellStably2D) {
    auto x = randomCloud<2>(800, 12.0, 31, Vector<2>(-6.0, 0.0));
    // Duplicates make several points share a cell far from random chance.
    for (int k = 0; k < 40; ++k) {
        x.push_back(x[static_cast<std::size_t>(k * 7)]);
    }
    checkCellOrder<2>(x, 1.3);
}

TEST(NeighbourSearchCellOrder, SortsByCellStably3D) {
    checkCellOrder<3>(randomCloud<3>(700, 6.0, 32), 0.9);
}

TEST(NeighbourSearchCellOrder, SortsSparseGridInTheSameOrder) {
    auto x = randomCloud<2>(300, 5.0, 33);
    x.push_back(Vector<2>(5.0e5, 2.0));
    checkCellOrder<2>(x, 1.0);
}

// ---- rebuilding ----------------------------------------------------------------------------

TEST(NeighbourSearch, RebuildIsIdenticalAndReusesStorage) {
    const auto a = randomCloud<2>(400, 8.0, 41);
    const auto b = randomCloud<2>(250, 5.0, 42);
    NeighbourSearch<2> search(1.0);
    NeighbourList list;
    search.build(a, list);
    const NeighbourList first = list;

    const auto* offsets = list.offsets.data();
    const auto* neighbours = list.neighbours.data();
    const auto* distances = list.distances.data();
    search.build(a, list);
    expectSameList<2>(list, first);
    EXPECT_EQ(list.offsets.data(), offsets);
    EXPECT_EQ(list.neighbours.data(), neighbours);
    EXPECT_EQ(list.distances.data(), distances);

    // Small motion, same N: pair count changes by far less than the 1/16 slack.
    auto moved = a;
    std::mt19937 rng(43);
    std::uniform_real_distribution<double> jitter(-0.01, 0.01);
    for (auto& p : moved) {
        p += Vector<2>(jitter(rng), jitter(rng));
    }
    search.build(moved, list);
    expectMatchesBruteForce<2>(list, moved, 1.0);
    EXPECT_EQ(list.offsets.data(), offsets);
    EXPECT_EQ(list.neighbours.data(), neighbours);
    EXPECT_EQ(list.distances.data(), distances);

    // Another set, then the first again: nothing stale survives.
    search.build(b, list);
    expectMatchesBruteForce<2>(list, b, 1.0);
    search.build(a, list);
    expectSameList<2>(list, first);
}
