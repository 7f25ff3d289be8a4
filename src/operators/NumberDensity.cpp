#include "operators/NumberDensity.hpp"

#include "core/Parallel.hpp"
#include "operators/OperatorChecks.hpp"

namespace mps {

template <int Dim>
void numberDensity(const Neighbourhood<Dim>& pairs, std::span<double> n) {
    detail::requireFieldSize("number density", "n", n.size(), pairs.list());
    pairs.require(Neighbourhood<Dim>::numberDensity, "number density");
    parallelFor(pairs.size(), [&](std::size_t i) {
        double sum = 0.0;
        pairs.forNumberDensityPairs(i, [&](std::size_t, double w) {
            sum += w; // eq (3)
        });
        n[i] = sum;
    });
}

template void numberDensity<2>(const Neighbourhood<2>&, std::span<double>);
template void numberDensity<3>(const Neighbourhood<3>&, std::span<double>);

} // namespace mps
