pressure:
  source: {type: numberDensity, relaxation: 1.0}
  solver: {type: PCG, preconditioner: DIC, tolerance: 1.0e-8, maxIter: 2000}
