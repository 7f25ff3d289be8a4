#include "operators/Laplacian.hpp"

#include "core/Parallel.hpp"
#include "operators/NeighboursWithin.hpp"
#include "operators/OperatorChecks.hpp"

#include <type_traits>

namespace mps {

namespace {

template <int Dim, class T>
void laplacianOf(const Neighbourhood<Dim>& pairs, std::span<const T> phi, std::span<T> result) {
    const auto& list = pairs.list();
    detail::requireFieldSize("laplacian", "phi", phi.size(), list);
    detail::requireFieldSize("laplacian", "result", result.size(), list);
    const double factor = detail::laplacianFactor(pairs);
    pairs.require(Neighbourhood<Dim>::laplacian, "laplacian");
    parallelFor(list.size(), [&](std::size_t i) {
        T sum;
        if constexpr (std::is_same_v<T, double>) {
            sum = 0.0;
        } else {
            sum = T::Zero();
        }
        pairs.forLaplacianPairs(i, [&](std::size_t j, double w) {
            sum += (phi[j] - phi[i]) * w; // eq (8), phi_j - phi_i
        });
        result[i] = factor * sum;
    });
}
} // namespace

template <int Dim>
void laplacian(const Neighbourhood<Dim>& pairs, std::span<const double> phi,
               std::span<double> result) {
    laplacianOf<Dim, double>(pairs, phi, result);
}

template <int Dim>
void laplacian(const Neighbourhood<Dim>& pairs,
               std::span<const std::type_identity_t<Vector<Dim>>> phi,
               std::span<std::type_identity_t<Vector<Dim>>> result) {
    laplacianOf<Dim, Vector<Dim>>(pairs, phi, result);
}

template void laplacian<2>(const Neighbourhood<2>&, std::span<const double>, std::span<double>);
template void laplacian<3>(const Neighbourhood<3>&, std::span<const double>, std::span<double>);
template void laplacian<2>(const Neighbourhood<2>&, std::span<const Vector<2>>,
                           std::span<Vector<2>>);
template void laplacian<3>(const Neighbourhood<3>&, std::span<const Vector<3>>,
                           std::span<Vector<3>>);

} // namespace mps
