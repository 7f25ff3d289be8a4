#pragma once

#include "momentumTransport/MomentumTransportModel.hpp"
#include "operators/ViscousLaplacian.hpp"

#include <span>
#include <vector>

namespace mps {

//- The viscous term of an eddy-viscosity closure: eq (22) with nu + nu_t per particle (nu_t from
//  the particle field `nutField`, 0 on walls and dummies) through the variable-viscosity
//  Laplacian, added to acc of fluid particles. Keeps its work arrays between steps.
template <int Dim>
class EddyViscosityTerm {
public:
    EddyViscosityTerm(const MomentumTransportContext<Dim>& ctx, ViscosityMean mean)
        : ctx_(ctx), mean_(mean) {}

    void add(const ParticleSet<Dim>& set, const NeighbourList& list, const char* nutField,
             std::span<Vector<Dim>> acc) const;

    //- nu + the largest nu_t of the set.
    double maxViscosity(const ParticleSet<Dim>& set, const char* nutField) const;

private:
    MomentumTransportContext<Dim> ctx_;
    ViscosityMean mean_;
    mutable std::vector<double> nuEffective_;
    mutable std::vector<Vector<Dim>> viscous_;
};

} // namespace mps
