# mpsStudy sweep of the resolution on the Taylor-Green vortex (docs/validation-taylorGreen.md):
# 50, 100 and 200 particles along a side, the tutorial's schemes, to t = 1 s; the observed order
# of the L2 velocity error is log2 of the ratio of successive errors.
# Run it with:  mpsStudy -case . -dict system/studyConvergence.yaml  (results in study/convergence/)
name: convergence
parameters:
  mpsSchemes.particleSpacing: [0.02, 0.01, 0.005]
parallel: 1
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
