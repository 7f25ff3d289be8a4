# system/mpsSolution.yaml -- the pressure Poisson equation and its linear solver.
pressure:
  # The variational projection (the pressure force is the adjoint of the number-density constraint,
  # docs/numerics-pressure.md "Variational projection") with the mixed source: it keeps the wave's
  # shape, where the standard pair with eq (2) widens it by a tenth (docs/validation-runup.md).
  projection: variational
  source:
    type: mixed            # velocity divergence + number-density deviation (Tanaka & Masunaga 2010)
    divergenceWeight: 1.0
    densityRelaxation: 0.05
  clampNegative: false     # the variational pair needs no clamp
  solver:
    type: PCG              # jacobi (eq 25, "without ICCG") | CG | PCG | cholmod (eqs 26-29)
    preconditioner: IC0    # zero-fill incomplete Cholesky: PCG + IC0 = ICCG (DIC: diagonal-only)
                           # | AMG (hypre BoomerAMG V-cycle; or {type: AMG, strongThreshold: 0.5})
                           # | smoothedAggregation (our multigrid, on every thread; or
                           #   {type: smoothedAggregation, setupInterval: 3}: solves per setup)
                           # | diagonal | none
    tolerance: 1.0e-8
    relTol: 0
    maxIter: 2000
    onFailure: stop        # stop | warn: what a non-converged solve does
