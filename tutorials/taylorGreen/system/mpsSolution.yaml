# system/mpsSolution.yaml -- the pressure Poisson equation and its linear solver.
pressure:
  source:
    type: numberDensity    # eq (2) (Koshizuka & Oka 1996) | mixed | higherOrder
    relaxation: 0.2        # gamma of eq (2), as the dam break's
  clampNegative: false     # the vortex's pressure is negative at its centres: no clamp
  solver:
    type: PCG              # jacobi (eq 25, "without ICCG") | CG | PCG | cholmod (eqs 26-29)
    preconditioner: IC0    # zero-fill incomplete Cholesky: PCG + IC0 = ICCG
    tolerance: 1.0e-8
    relTol: 0
    maxIter: 2000
    onFailure: stop        # stop | warn: what a non-converged solve does
