pressure:
  source: {type: numberDensity, relaxation: 0.2}
  clampNegative: true
  solver: {type: PCG, preconditioner: DIC, tolerance: 1.0e-8, maxIter: 2000}
