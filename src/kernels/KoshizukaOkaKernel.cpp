#include "kernels/KoshizukaOkaKernel.hpp"

namespace mps {

namespace {

RegisterModel<Kernel::Registry> registerKoshizukaOka{
    {"KF4",
     {"koshizukaOka"},
     "piecewise quadratic 2 - 4q^2 | 4(1 - q)^2, C1 at q = 1/2; no coefficients",
     [](const Dictionary&) -> std::unique_ptr<Kernel> {
         return std::make_unique<KoshizukaOkaKernel>();
     }}};

} // namespace

} // namespace mps
