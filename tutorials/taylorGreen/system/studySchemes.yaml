# mpsStudy sweep of the schemes on the Taylor-Green vortex (docs/validation-taylorGreen.md): the
# pressure gradient, its corrective matrix, the Laplacian and the particle shifting, at the
# tutorial's 100 x 100 particles to t = 1 s (36 runs, about 6 minutes on two cores).
# Run it with:  mpsStudy -case . -dict system/studySchemes.yaml   (results in study/schemes/)
name: schemes
parameters:
  mpsSchemes.gradient: [minimumPressure, standard, CMPS]
  mpsSchemes.gradientCorrection: [false, true]
  mpsSchemes.laplacian: [standard, higherOrder]
  mpsSchemes.shifting: [none, Xu, Lind]
parallel: 2
metrics:
  energyError:    # kinetic energy against the exact vortex's at the last time, %
    command: validation/taylorGreen -case .
    pattern: 'energyError = ([-+.0-9eE]+)%'
  velocityError:  # L2 velocity error at the last time, %
    command: validation/taylorGreen -case .
    pattern: 'velocityError = ([-+.0-9eE]+)%'
  nuFit:          # the decay's viscosity over the fluid's (1: exact)
    command: validation/taylorGreen -case .
    pattern: '= ([-+.0-9eE]+) nu'
pareto: velocityError
