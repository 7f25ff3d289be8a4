#include "pressure/PressureMatrix.hpp"

#include "core/Error.hpp"
#include "operators/OperatorChecks.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/core.h>

namespace mps {

void PressureMatrix::assemble(std::span<const ParticleKind> kinds,
                              std::span<const std::uint8_t> surface, const NeighbourList& list,
                              const Kernel& kernel, double reLaplacian, double laplacianCoefficient,
                              double diagonalShift) {
    const char* op = "pressure matrix";
    detail::requireRadius(op, list, reLaplacian);
    detail::requireFieldSize(op, "kinds", kinds.size(), list);
    detail::requireFieldSize(op, "surface", surface.size(), list);
    if (!(laplacianCoefficient > 0.0) || !(diagonalShift >= 0.0) || !std::isfinite(diagonalShift)) {
        throw Error(fmt::format("{}: Laplacian coefficient {} must be positive and the diagonal "
                                "shift {} finite and non-negative",
                                op, laplacianCoefficient, diagonalShift));
    }
    const std::size_t n = list.size();

    // Unknown numbering in particle order, and an upper bound of the number of entries.
    unknownOf_.resize(n);
    particleOf_.clear();
    std::size_t bound = 0;
    for (std::size_t i = 0; i < n; ++i) {
        if (isUnknown(kinds[i], surface[i])) {
            unknownOf_[i] = static_cast<Index>(particleOf_.size());
            particleOf_.push_back(static_cast<Index>(i));
            bound += list.of(i).size() + 1;
        } else {
            unknownOf_[i] = -1;
        }
    }
    const auto m = static_cast<Index>(particleOf_.size());
    touchesSurface_.assign(particleOf_.size(), 0);
    diagonalPosition_.resize(particleOf_.size());

    // resize() keeps the value/index storage (it only clears it; the outer index array is
    // reallocated when the number of unknowns changes). The storage grows, with 1/16 slack, only
    // when the bound exceeds its capacity, and is trimmed to the real count below without freeing.
    matrix_.resize(m, m);
    matrix_.data().resize(static_cast<Index>(bound), 1.0 / 16.0);
    Index* outer = matrix_.outerIndexPtr();
    Index* inner = matrix_.innerIndexPtr();
    double* values = matrix_.valuePtr();

    Index nnz = 0;
    for (Index k = 0; k < m; ++k) {
        const auto i = static_cast<std::size_t>(particleOf_[static_cast<std::size_t>(k)]);
        outer[k] = nnz;
        const auto neighbours = list.of(i);
        const auto distances = list.distancesOf(i);
        double sumW = 0.0;
        Index diagonal = -1;
        for (std::size_t q = 0; q < neighbours.size(); ++q) {
            const auto j = static_cast<std::size_t>(neighbours[q]);
            const double r = distances[q];
            if (r >= reLaplacian || kinds[j] == ParticleKind::dummy) {
                continue;
            }
            const double w = kernel.weight(r, reLaplacian);
            if (!(w > 0.0)) {
                continue;
            }
            sumW += w; // eq (8): every non-dummy neighbour adds to A_ii
            const Index col = unknownOf_[j];
            if (col < 0) {
                touchesSurface_[static_cast<std::size_t>(k)] = 1; // P_j = 0: no column
                continue;
            }
            if (diagonal < 0 && col > k) {
                diagonal = nnz;
                inner[nnz++] = k;
            }
            inner[nnz] = col;
            values[nnz++] = -laplacianCoefficient * w; // eq (8): A_ij = -c w_ij
        }
        if (diagonal < 0) {
            diagonal = nnz;
            inner[nnz++] = k;
        }
        values[diagonal] = laplacianCoefficient * sumW + diagonalShift;
        diagonalPosition_[static_cast<std::size_t>(k)] = diagonal;
    }
    outer[m] = nnz;
    matrix_.resizeNonZeros(nnz);

#ifndef NDEBUG
    if (symmetryError() != 0.0) {
        throw Error(
            fmt::format("{}: assembled matrix is not symmetric (error {})", op, symmetryError()));
    }
#endif
}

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
