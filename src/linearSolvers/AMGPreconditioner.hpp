#pragma once

#include "linearSolvers/Preconditioner.hpp"

#include <memory>

namespace mps {

//- Algebraic multigrid, one BoomerAMG V-cycle per apply (`preconditioner: AMG`; Henson & Yang
//  2002, "BoomerAMG: a parallel algebraic multigrid solver and preconditioner"; hypre reference
//  manual, HYPRE_BoomerAMG*). Settings (key, default): `coarsening` HMIS, `interpolation`
//  extendedI (ext+i, at most 4 weights per row), `smoother` symmetricGaussSeidel, one sweep down
//  and one up, `strongThreshold` 0.25 (hypre's value for 2D Laplacians), `cycles` 1, Gaussian
//  elimination on the coarsest level (at most 9 unknowns). Coefficients in the map form:
//  `preconditioner: {type: AMG, strongThreshold: 0.25}`.
//
//  SPD, as CG needs: restriction = P^T (Galerkin coarse matrices P^T A P, SPD), the up-sweep is
//  the adjoint of the down-sweep (forward Gauss-Seidel down, backward up, the same number of
//  sweeps, lexicographic order; or l1-Jacobi, symmetric itself), the coarsest solve is exact, and
//  each apply starts from z = 0 with a fixed number of cycles, so M^-1 is a fixed linear operator
//  (I - E^k) A^-1 with E the A-self-adjoint error propagator of one V-cycle.
//
//  Serial on MPI_COMM_SELF (HypreSession.hpp); Debian's hypre has no OpenMP, and its setup is
//  deterministic (the PMIS/HMIS random measures use a fixed seed), so results are the same bits
//  run to run and for any thread count of the rest of the solver.
class AMGPreconditioner final : public Preconditioner {
public:
    enum class Coarsening { HMIS, PMIS, Falgout };
    enum class Interpolation { extendedI, standard, classical, direct };
    enum class Smoother { symmetricGaussSeidel, l1GaussSeidel, l1Jacobi };

    struct Settings {
        Coarsening coarsening = Coarsening::HMIS;
        Interpolation interpolation = Interpolation::extendedI;
        Smoother smoother = Smoother::symmetricGaussSeidel;
        double strongThreshold = 0.25; // in (0, 1)
        int sweeps = 1;                // smoothing sweeps per level, down and up (>= 1)
        int cycles = 1;                // V-cycles per apply (>= 1)

        //- From the preconditioner's coefficients (an empty dictionary: all defaults).
        static Settings read(const Dictionary& coeffs);
    };

    explicit AMGPreconditioner(const Settings& settings);
    ~AMGPreconditioner() override;
    AMGPreconditioner(const AMGPreconditioner&) = delete;
    AMGPreconditioner& operator=(const AMGPreconditioner&) = delete;

    //- Copy A into hypre and build the hierarchy (starts MPI and hypre on the first call).
    void update(const SparseMatrix& A) override;
    void apply(const Eigen::VectorXd& r, Eigen::VectorXd& z) const override;
    std::string name() const override { return "AMG"; }

    const Settings& settings() const { return settings_; }

private:
    struct Hypre; // hypre's handles, kept out of this header (no hypre or MPI include for users)
    Settings settings_;
    std::unique_ptr<Hypre> hypre_;
};

} // namespace mps
