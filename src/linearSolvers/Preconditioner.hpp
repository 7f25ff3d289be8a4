#pragma once

#include "core/Dictionary.hpp"
#include "core/Registry.hpp"
#include "linearSolvers/SparseMatrix.hpp"
#include "linearSolvers/UnknownIdentity.hpp"

#include <Eigen/Core>
#include <memory>
#include <string>

namespace mps {

//- A symmetric positive definite approximation M of the pressure matrix A for PCG (family
//  "preconditioner"): update() builds it for a matrix, apply() returns z = M^-1 r.
class Preconditioner {
public:
    static constexpr const char* familyName = "preconditioner";
    using Registry = mps::Registry<Preconditioner, const Dictionary&>;

    virtual ~Preconditioner() = default;

    //- Build M for A (called once per solve: the matrix changes every time step). Throws Error
    //  if A has a missing or non-positive diagonal entry.
    virtual void update(const SparseMatrix& A) = 0;

    //- Which particle each unknown of the next update()'s matrix is. A preconditioner may keep
    //  its setup from one update to the next when the particles are the same; the default
    //  ignores it (every update builds anew), as does an update without it.
    virtual void identify(const UnknownIdentity& /*identity*/) {}
    //- Build anew at the next update: what a run continued from a written time will do.
    virtual void dropKeptSetup() {}
    //- The iterations PCG took with the last update's preconditioner (a kept setup may judge
    //  from them whether it still serves).
    virtual void solved(int /*iterations*/) {}

    //- z = M^-1 r for the matrix of the last update(); r and z must not alias.
    virtual void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const = 0;

    //- Registered name ("IC0", "DIC", "AMG", "diagonal", "none").
    virtual std::string name() const = 0;

    //- From a PCG solver dictionary: key `preconditioner`, a name or a map `{type: NAME, ...}`
    //  with the model's coefficients (the factory receives those, an empty dictionary for the
    //  name form); defaultName when absent.
    static std::unique_ptr<Preconditioner> New(const Dictionary& solverDict,
                                               const std::string& defaultName);
};

} // namespace mps
