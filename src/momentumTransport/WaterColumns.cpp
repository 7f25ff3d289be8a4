#include "momentumTransport/WaterColumns.hpp"

#include "core/Error.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace mps {

namespace {

// One integer per column: the horizontal cell indices packed (2^21 cells a side in 3D).
template <int Dim>
long long columnKey(const Vector<Dim>& x, double spacing) {
    const auto cell = [&](int d) { return static_cast<long long>(std::floor(x[d] / spacing)); };
    if constexpr (Dim == 2) {
        return cell(0);
    } else {
        return (cell(0) + (1LL << 20)) * (1LL << 21) + (cell(1) + (1LL << 20));
    }
}

} // namespace

template <int Dim>
WaterColumns<Dim>::WaterColumns(double spacing) : spacing_(spacing) {
    if (!(spacing > 0.0)) {
        throw Error(fmt::format("water columns: particle spacing {} must be > 0", spacing));
    }
}

template <int Dim>
void WaterColumns<Dim>::update(const ParticleSet<Dim>& set) {
    const std::size_t n = set.size();
    const auto& x = set.positions();
    const auto& kinds = set.kinds();
    constexpr int up = Dim - 1;
    z_.assign(n, undefined);
    depth_.assign(n, undefined);
    order_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if ((kinds[i] == ParticleKind::fluid || isWallLike(kinds[i])) && x[i].allFinite()) {
            order_.emplace_back(columnKey<Dim>(x[i], spacing_), i);
        }
    }
    // Within a column, bottom to top.
    std::sort(order_.begin(), order_.end(), [&](const auto& a, const auto& b) {
        return a.first != b.first ? a.first < b.first : x[a.second][up] < x[b.second][up];
    });
    const double half = 0.5 * spacing_;
    for (std::size_t begin = 0; begin < order_.size();) {
        std::size_t end = begin;
        double fluidTop = -std::numeric_limits<double>::infinity();
        while (end < order_.size() && order_[end].first == order_[begin].first) {
            const std::size_t i = order_[end].second;
            if (kinds[i] == ParticleKind::fluid) {
                fluidTop = std::max(fluidTop, x[i][up]);
            }
            ++end;
        }
        // Walking up the column, the bed of a fluid particle is the last wall passed.
        double bed = undefined;
        for (std::size_t k = begin; k < end; ++k) {
            const std::size_t i = order_[k].second;
            if (isWallLike(kinds[i])) {
                bed = x[i][up] + half;
            } else if (!std::isnan(bed)) {
                z_[i] = std::max(0.0, x[i][up] - bed);
                depth_[i] = fluidTop + half - bed;
            }
        }
        begin = end;
    }
}

template class WaterColumns<2>;
template class WaterColumns<3>;

} // namespace mps
