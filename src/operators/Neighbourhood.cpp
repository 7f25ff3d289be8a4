#include "operators/Neighbourhood.hpp"

#include "operators/OperatorChecks.hpp"

namespace mps {

template <int Dim>
double Neighbourhood<Dim>::radius(Kind kind) const {
    const auto& d = *discretisation_;
    return kind == numberDensity ? d.numberDensity().re
           : kind == laplacian   ? d.laplacian().re
                                 : d.gradient().re;
}

template <int Dim>
void Neighbourhood<Dim>::require(Kind kind, const char* op) const {
    detail::requireRadius(op, *list_, radius(kind));
}

template class Neighbourhood<2>;
template class Neighbourhood<3>;

} // namespace mps
