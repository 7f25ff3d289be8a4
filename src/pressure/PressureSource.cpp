#include "pressure/PressureSource.hpp"

namespace mps {

template <int Dim>
std::unique_ptr<PressureSource<Dim>> PressureSource<Dim>::New(const Dictionary& pressureDict) {
    const Dictionary coeffs = pressureDict.modelCoeffs("source");
    const auto& entry = pressureDict.isDict("source")
                            ? coeffs.select<Registry>("type")
                            : pressureDict.selectOrDefault<Registry>("source", "numberDensity");
    return entry.factory(coeffs);
}

template class PressureSource<2>;
template class PressureSource<3>;

} // namespace mps
