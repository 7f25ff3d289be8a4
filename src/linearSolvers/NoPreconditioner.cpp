#include "linearSolvers/NoPreconditioner.hpp"

namespace mps {

namespace {

RegisterModel<Preconditioner::Registry> registerNone{
    {"none",
     {},
     "no preconditioner (M = I): plain conjugate gradients",
     [](const Dictionary&) -> std::unique_ptr<Preconditioner> {
         return std::make_unique<NoPreconditioner>();
     }}};

} // namespace

} // namespace mps
