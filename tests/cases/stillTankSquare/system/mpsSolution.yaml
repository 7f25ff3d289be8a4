# The dam-break tutorial's pressure equation: eq (2) with relaxation 0.2, negative pressures
# clamped, ICCG.
pressure:
  source: {type: numberDensity, relaxation: 0.2}
  clampNegative: true
  solver: {type: PCG, preconditioner: IC0, tolerance: 1.0e-8, maxIter: 2000}
