#include "pressure/PressureMatrix.hpp"

#include "core/Error.hpp"
#include "core/Parallel.hpp"
#include "operators/OperatorChecks.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace mps {

template <int Dim>
void PressureMatrix::assemble(std::span<const ParticleKind> kinds,
                              std::span<const std::uint8_t> surface,
                              const Neighbourhood<Dim>& pairs, double laplacianCoefficient,
                              double diagonalShift) {
    const char* op = "pressure matrix";
    const NeighbourList& list = pairs.list();
    pairs.require(Neighbourhood<Dim>::laplacian, op);
    const double reLaplacian = pairs.discretisation().laplacian().re;
    detail::requireFieldSize(op, "kinds", kinds.size(), list);
    detail::requireFieldSize(op, "surface", surface.size(), list);
    if (!(laplacianCoefficient > 0.0) || !(diagonalShift >= 0.0) || !std::isfinite(diagonalShift)) {
        throw Error(fmt::format("{}: Laplacian coefficient {} must be positive and the diagonal "
                                "shift {} finite and non-negative",
                                op, laplacianCoefficient, diagonalShift));
    }
    const std::size_t n = list.size();

    // Unknown numbering in particle order.
    unknownOf_.resize(n);
    particleOf_.clear();
    for (std::size_t i = 0; i < n; ++i) {
        if (isUnknown(kinds[i], surface[i])) {
            unknownOf_[i] = static_cast<Index>(particleOf_.size());
            particleOf_.push_back(static_cast<Index>(i));
        } else {
            unknownOf_[i] = -1;
        }
    }
    const auto m = static_cast<Index>(particleOf_.size());
    touchesSurface_.assign(particleOf_.size(), 0);
    diagonalPosition_.resize(particleOf_.size());

    // Row k's entries: the non-dummy neighbours j with r < re_lap that are unknowns (a
    // free-surface j, P_j = 0, adds to A_ii only), and the diagonal. (Every kernel is positive
    // inside re, so this is the pattern of w_ij > 0; pass 1 needs no kernel evaluation.)
    const auto entersRow = [&](std::size_t j, double r) {
        return r < reLaplacian && kinds[j] != ParticleKind::dummy;
    };
    // Pass 1, per row (parallel): the row lengths, into the row starts.
    rowStart_.resize(static_cast<std::size_t>(m) + 1);
    rowStart_[0] = 0;
    parallelFor(static_cast<std::size_t>(m), [&](std::size_t k) {
        const auto i = static_cast<std::size_t>(particleOf_[k]);
        const auto neighbours = list.of(i);
        const auto distances = list.distancesOf(i);
        Index length = 1; // the diagonal
        for (std::size_t q = 0; q < neighbours.size(); ++q) {
            const auto j = static_cast<std::size_t>(neighbours[q]);
            length += entersRow(j, distances[q]) && unknownOf_[j] >= 0;
        }
        rowStart_[k + 1] = length;
    });
    for (std::size_t k = 0; k < static_cast<std::size_t>(m); ++k) {
        rowStart_[k + 1] += rowStart_[k];
    }
    const Index nnz = rowStart_[static_cast<std::size_t>(m)];

    // resize() keeps the value/index storage (it only clears it; the outer index array is
    // reallocated when the number of unknowns changes). The storage grows, with 1/16 slack, only
    // when the count exceeds its capacity.
    matrix_.resize(m, m);
    matrix_.data().resize(nnz, 1.0 / 16.0);
    Index* outer = matrix_.outerIndexPtr();
    Index* inner = matrix_.innerIndexPtr();
    double* values = matrix_.valuePtr();

    // Pass 2, per row (parallel): the entries in column order (neighbour rows are sorted by
    // index and unknowns are numbered in particle order), the diagonal in its place.
    parallelFor(static_cast<std::size_t>(m), [&](std::size_t kk) {
        const auto k = static_cast<Index>(kk);
        const auto i = static_cast<std::size_t>(particleOf_[kk]);
        Index at = rowStart_[kk];
        outer[k] = at;
        double sumW = 0.0;
        Index diagonal = -1;
        pairs.forLaplacianPairs(i, [&](std::size_t j, double w) { // in column order
            if (kinds[j] == ParticleKind::dummy) {
                return;
            }
            sumW += w; // eq (8): every non-dummy neighbour adds to A_ii
            const Index col = unknownOf_[j];
            if (col < 0) {
                touchesSurface_[kk] = 1; // P_j = 0: no column
                return;
            }
            if (diagonal < 0 && col > k) {
                diagonal = at;
                inner[at++] = k;
            }
            inner[at] = col;
            values[at++] = -laplacianCoefficient * w; // eq (8): A_ij = -c w_ij
        });
        if (diagonal < 0) {
            diagonal = at;
            inner[at++] = k;
        }
        values[diagonal] = laplacianCoefficient * sumW + diagonalShift;
        diagonalPosition_[kk] = diagonal;
    });
    outer[m] = nnz;
    matrix_.resizeNonZeros(nnz);

#ifndef NDEBUG
    if (symmetryError() != 0.0) {
        throw Error(
            fmt::format("{}: assembled matrix is not symmetric (error {})", op, symmetryError()));
    }
#endif
}

template void PressureMatrix::assemble(std::span<const ParticleKind>, std::span<const std::uint8_t>,
                                       const Neighbourhood<2>&, double, double);
template void PressureMatrix::assemble(std::span<const ParticleKind>, std::span<const std::uint8_t>,
                                       const Neighbourhood<3>&, double, double);

double PressureMatrix::diagonal(Index unknown) const {
    return matrix_.valuePtr()[diagonalPosition_[static_cast<std::size_t>(unknown)]];
}

void PressureMatrix::addToDiagonal(Index unknown, double value) {
    matrix_.valuePtr()[diagonalPosition_[static_cast<std::size_t>(unknown)]] += value;
}

double PressureMatrix::symmetryError() const {
    // Look up A_ji for every stored A_ij by binary search in the sorted row j.
    const Index* outer = matrix_.outerIndexPtr();
    const Index* inner = matrix_.innerIndexPtr();
    const double* values = matrix_.valuePtr();
    double error = 0.0;
    for (Index i = 0; i < matrix_.rows(); ++i) {
        for (Index p = outer[i]; p < outer[i + 1]; ++p) {
            const Index j = inner[p];
            const Index* begin = inner + outer[j];
            const Index* end = inner + outer[j + 1];
            const Index* it = std::lower_bound(begin, end, i);
            const double mirror = (it != end && *it == i) ? values[it - inner] : 0.0;
            error = std::max(error, std::abs(values[p] - mirror));
        }
    }
    return error;
}

} // namespace mps
