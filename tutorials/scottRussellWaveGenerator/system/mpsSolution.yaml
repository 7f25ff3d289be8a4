# system/mpsSolution.yaml -- the pressure Poisson equation and its linear solver.
pressure:
  source:
    type: numberDensity    # eq (2) (Koshizuka & Oka 1996) | mixed (Tanaka & Masunaga 2010)
    relaxation: 0.2        # gamma of eq (2); 0.2 as in the Koshizuka-lab sample program
  clampNegative: true      # p = max(p, 0) after the solve, as the sample program does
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
