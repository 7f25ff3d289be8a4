#include "kernels/BelytschkoQuarticKernel.hpp"

namespace mps {

namespace {

RegisterModel<Kernel::Registry> registerBelytschkoQuartic{
    {"KF3",
     {"belytschkoQuartic"},
     "quartic polynomial 1 - 6q^2 + 8q^3 - 3q^4; no coefficients",
     [](const Dictionary&) -> std::unique_ptr<Kernel> {
         return std::make_unique<BelytschkoQuarticKernel>();
     }}};

} // namespace

} // namespace mps
