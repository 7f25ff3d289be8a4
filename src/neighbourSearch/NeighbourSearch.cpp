#include "neighbourSearch/NeighbourSearch.hpp"

#include "core/Error.hpp"
#include "core/GrowingStorage.hpp"
#include "core/Log.hpp"
#include "core/Parallel.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <fmt/core.h>

namespace mps {

namespace {

double checkedRadius(double radius) {
    // radius^2 must be a positive finite double too: the inclusion test compares squares.
    if (!(radius > 0.0 && std::isfinite(radius * radius) && radius * radius > 0.0)) {
        throw Error(fmt::format("neighbour search: the radius must be positive, between 1e-150 "
                                "and 1e150, got {}",
                                radius));
    }
    return radius;
}

//- The documented inclusion metric: axes summed in order, so every caller rounds alike.
template <int Dim>
inline double squaredLength(const Vector<Dim>& delta) {
    double d2 = 0.0;
    for (int d = 0; d < Dim; ++d) {
        d2 += delta[d] * delta[d];
    }
    return d2;
}

//- A period shorter than two radii would let one pair meet twice within the radius.
void checkPeriods(const Periodicity& periodicity, double radius) {
    for (int d = 0; d < Periodicity::maxDim; ++d) {
        const double length = periodicity.length[static_cast<std::size_t>(d)];
        if (periodicity.along(d) && !(length >= 2.0 * radius)) {
            throw Error(fmt::format("neighbour search: the period {} along axis {} is shorter "
                                    "than two search radii (2 x {}): a pair would be neighbours "
                                    "through two images",
                                    length, d, radius));
        }
    }
}

//- Sort one row by neighbour index, carrying the distances. Rows of cell-sorted particles are
//  already in order (runs come in increasing slot order), so the check is the common path.
void sortRow(Index* ids, double* dist, std::size_t len,
             std::vector<std::pair<Index, double>>& scratch) {
    if (std::is_sorted(ids, ids + len)) {
        return;
    }
    constexpr std::size_t insertionLimit = 32;
    if (len <= insertionLimit) {
        for (std::size_t a = 1; a < len; ++a) {
            const Index id = ids[a];
            const double r = dist[a];
            std::size_t b = a;
            for (; b > 0 && ids[b - 1] > id; --b) {
                ids[b] = ids[b - 1];
                dist[b] = dist[b - 1];
            }
            ids[b] = id;
            dist[b] = r;
        }
        return;
    }
    scratch.resize(len);
    for (std::size_t a = 0; a < len; ++a) {
        scratch[a] = {ids[a], dist[a]};
    }
    std::sort(scratch.begin(), scratch.end(),
              [](const auto& p, const auto& q) { return p.first < q.first; });
    for (std::size_t a = 0; a < len; ++a) {
        ids[a] = scratch[a].first;
        dist[a] = scratch[a].second;
    }
}

} // namespace

template <int Dim>
NeighbourSearch<Dim>::NeighbourSearch(double radius, double maxCellsPerParticle,
                                      const Periodicity& periodicity)
    : radius_(checkedRadius(radius)),
      cells_(radius, maxCellsPerParticle, periodicity, CellList<Dim>::maxReach) {
    checkPeriods(periodicity, radius_);
}

template <int Dim>
template <bool Periodic>
std::size_t NeighbourSearch<Dim>::countRow(std::size_t i, double radius2, AcceptMask& mask) const {
    const auto xs = cells_.sortedPositions();
    const auto self = static_cast<std::size_t>(cells_.slotOf()[i]);
    const Vector<Dim>& xi = xs[self];
    const Periodicity& periodic = cells_.periodicity();
    typename CellList<Dim>::Ranges ranges;
    const int m = cells_.neighbourRanges(i, ranges);
    std::size_t candidates = 0;
    for (int r = 0; r < m; ++r) {
        candidates += ranges[r].end - ranges[r].begin;
    }
    mask.word.fill(0);
    mask.complete = candidates <= AcceptMask::bits;
    std::size_t count = 0;
    if (mask.complete) {
        std::size_t position = 0; // of the candidate in the row's runs
        for (int r = 0; r < m; ++r) {
            for (std::size_t k = ranges[r].begin; k < ranges[r].end; ++k, ++position) {
                const double d2 =
                    squaredLength<Dim>(periodic.displacement<Periodic, Dim>(xi, xs[k]));
                const auto accept = static_cast<std::uint64_t>((d2 < radius2) & (k != self));
                mask.word[position / 64] |= accept << (position % 64);
                count += accept;
            }
        }
        return count;
    }
    for (int r = 0; r < m; ++r) {
        for (std::size_t k = ranges[r].begin; k < ranges[r].end; ++k) {
            count += squaredLength<Dim>(periodic.displacement<Periodic, Dim>(xi, xs[k])) < radius2;
        }
    }
    // i itself was counted (d2 = 0 < radius2).
    return count - 1;
}

template <int Dim>
template <bool Periodic>
void NeighbourSearch<Dim>::fillRow(std::size_t i, double radius2, const AcceptMask& mask,
                                   NeighbourList& list) const {
    const auto xs = cells_.sortedPositions();
    const auto order = cells_.order();
    const auto self = static_cast<std::size_t>(cells_.slotOf()[i]);
    const Vector<Dim>& xi = xs[self];
    const Periodicity& periodic = cells_.periodicity();
    typename CellList<Dim>::Ranges ranges;
    const int m = cells_.neighbourRanges(i, ranges);
    const std::size_t begin = list.offsets[i];
    const std::size_t length = list.offsets[i + 1] - begin;
    Index* ids = list.neighbours.data() + begin;
    double* dist = list.distances.data() + begin; // d2 until the square roots at the end
    std::size_t accepted = 0;
    if (mask.complete) {
        // The accepted positions, in increasing order: walk the runs alongside. The distance is
        // recomputed by the same expression as in the count pass, so it has the same bits.
        int r = 0;
        std::size_t runFirst = 0; // position of ranges[r].begin in the row
        for (int w = 0; w < AcceptMask::words; ++w) {
            for (std::uint64_t bits = mask.word[w]; bits != 0; bits &= bits - 1) {
                const std::size_t position = 64 * static_cast<std::size_t>(w) +
                                             static_cast<std::size_t>(std::countr_zero(bits));
                while (position >= runFirst + (ranges[r].end - ranges[r].begin)) {
                    runFirst += ranges[r].end - ranges[r].begin;
                    ++r;
                }
                const std::size_t k = ranges[r].begin + (position - runFirst);
                if (accepted < length) {
                    ids[accepted] = order[k];
                    dist[accepted] =
                        squaredLength<Dim>(periodic.displacement<Periodic, Dim>(xi, xs[k]));
                }
                ++accepted;
            }
        }
    } else {
        // Branch-free compaction: each candidate is written at the cursor, which advances only
        // for accepted ones (the accept pattern is random, a branch on it would mispredict
        // often). The guard keeps the writes inside the row; it only turns false once the row is
        // complete.
        for (int r = 0; r < m; ++r) {
            for (std::size_t k = ranges[r].begin; k < ranges[r].end; ++k) {
                const double d2 =
                    squaredLength<Dim>(periodic.displacement<Periodic, Dim>(xi, xs[k]));
                if (accepted < length) {
                    ids[accepted] = order[k];
                    dist[accepted] = d2;
                }
                accepted += static_cast<std::size_t>((d2 < radius2) & (k != self));
            }
        }
    }
    if (accepted != length) {
        // Only possible if the two passes round d2 differently (e.g. FMA contraction in one
        // loop only): fail loudly rather than leave a corrupt row.
        throw Error(fmt::format("neighbour search: internal error, particle {} has {} neighbours "
                                "in the fill pass against {} counted; build without "
                                "-ffast-math/-ffp-contract=fast",
                                i, accepted, length));
    }
    thread_local std::vector<std::pair<Index, double>> scratch;
    sortRow(ids, dist, length, scratch);
    // Packed square roots while the row is in cache (Eigen's are vectorised, std::sqrt in a loop
    // is not because of errno; both are correctly rounded, so the bits are the same).
    auto row = Eigen::Map<Eigen::ArrayXd>(dist, static_cast<Eigen::Index>(length));
    row = row.sqrt();
}

template <int Dim>
void NeighbourSearch<Dim>::build(std::span<const Vector<Dim>> x, NeighbourList& list) {
    cells_.bin(x);
    if (!cells_.isDense() && !warnedSparse_) {
        warnedSparse_ = true;
        double gridCells = 1.0;
        for (int d = 0; d < Dim; ++d) {
            gridCells *= cells_.axisCells()[d];
        }
        Log::warning("neighbour search: {} particles spread over a grid of {:.3g} cells; using a "
                     "sparse cell grid (exact, slower). A particle may have left the domain.",
                     x.size(), gridCells);
    }

    list.periodicity = cells_.periodicity();
    if (list.periodicity.any()) {
        buildRows<true>(list);
    } else {
        buildRows<false>(list);
    }
}

template <int Dim>
template <bool Periodic>
void NeighbourSearch<Dim>::buildRows(NeighbourList& list) {
    const std::size_t n = cells_.size();
    const double radius2 = radius_ * radius_;
    list.radius = radius_;
    list.offsets.resize(n + 1);
    list.offsets[0] = 0;

    // Count pass: independent per particle.
    masks_.resize(n);
    parallelFor(
        n, [&](std::size_t i) { list.offsets[i + 1] = countRow<Periodic>(i, radius2, masks_[i]); });
    for (std::size_t i = 0; i < n; ++i) {
        list.offsets[i + 1] += list.offsets[i];
    }

    const std::size_t pairs = list.offsets[n];
    resizeWithSlack(list.neighbours, pairs);
    resizeWithSlack(list.distances, pairs);

    // Fill pass: rows are disjoint, independent per particle (sort scratch per thread).
    parallelFor(n, [&](std::size_t i) { fillRow<Periodic>(i, radius2, masks_[i], list); });
}

template <int Dim>
std::vector<Index> NeighbourSearch<Dim>::cellOrder(std::span<const Vector<Dim>> x) {
    cells_.bin(x);
    const auto order = cells_.order();
    return {order.begin(), order.end()};
}

template class NeighbourSearch<2>;
template class NeighbourSearch<3>;

} // namespace mps
