# The best of the settings measured so far (docs/validation.md, hydrostatic tank): the
# variational projection with the radii of system/mpsSchemes.yaml.
pressure:
  source: {type: mixed, densityRelaxation: 0.05}
  projection: variational
  solver: {type: PCG, preconditioner: IC0, tolerance: 1.0e-8, maxIter: 2000}
