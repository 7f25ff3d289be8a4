#pragma once

#include "pressure/PressureSource.hpp"

#include <cstdint>
#include <vector>

namespace mps {

//- Tanaka & Masunaga 2010 (JCP 229:4279): velocity divergence of u* plus a number-density
//  deviation at the start of the step,
//    <lap P>_i = (rho/dt) beta <div u*>_i - gamma (rho/dt^2) (n^k_i - n0)/n0,   i.e.
//    b_i = -beta <div u*>_i / dt + gamma (n^k_i - n0) / (n0 dt^2)
//  with beta = `divergenceWeight` (1 in the published form; polymps uses 1 - gamma) and
//  gamma = `densityRelaxation`. Compression (div u* < 0, n^k > n0) gives b > 0.
//
//  <div u*> is the KO96 divergence (operators/Divergence.hpp) at r_e,grad with n0_grad, the radius
//  of the gradient that corrects the velocity. Every particle kind enters the sum (walls and
//  dummies with their own velocity), as every kind enters n: the divergence term is the rate of
//  change of the number density of the other term, and both must see the same neighbours.
//
//  UNVERIFIED: Tanaka & Masunaga's own gamma (the paper was not read). The form was checked in
//  the public seepls/ParticleMethodSimulation code; the default gamma = 0.01 is the value of the
//  polymps inputs.
template <int Dim>
class MixedSource final : public PressureSource<Dim> {
public:
    //- Throws Error unless 0 < divergenceWeight <= 1 and 0 <= densityRelaxation <= 1.
    MixedSource(double divergenceWeight, double densityRelaxation);

    void compute(const PressureSourceInput<Dim>& in, std::span<double> b) override;
    bool needsPreviousNumberDensity() const override { return true; }
    std::string name() const override { return "mixed"; }

    double divergenceWeight() const { return divergenceWeight_; }
    double densityRelaxation() const { return densityRelaxation_; }

private:
    double divergenceWeight_;
    double densityRelaxation_;
    std::vector<double> divergence_;         // work buffer, kept between steps
    std::vector<std::uint8_t> participates_; // all ones
};

} // namespace mps
