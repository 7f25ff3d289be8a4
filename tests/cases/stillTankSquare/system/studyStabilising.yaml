# mpsStudy sweep of the stabilising options on the still tank (docs/validation-still-water.md,
# "The square lattice over 10 s"): the corrective matrix, the Laplacian and the shifting.
# Run it in a copy:  cp -r tests/cases/stillTankSquare /tmp/st && cd /tmp/st &&
#   mpsStudy -case . -dict system/studyStabilising.yaml   (results in study/stabilising/)
name: stabilising
parameters:
  mpsSchemes.gradientCorrection: [false, true]
  mpsSchemes.laplacian: [standard, higherOrder]
  mpsSchemes.shifting: [none, Xu, Lind]
parallel: 2
metrics:
  speedRatio:     # largest fluid speed over sqrt(g H) from t = 1 s on (target 0.005)
    command: validation/stillTank -case .
    pattern: 'speedRatio = ([-+.0-9eE]+)'
  bottomError:    # mean bottom-pressure error over the last second, of rho g H (target 0.01)
    command: validation/stillTank -case .
    pattern: 'bottomError = ([-+.0-9eE]+)'
  rmsError:       # mean RMS pressure error over the last second, of rho g H (target 0.01)
    command: validation/stillTank -case .
    pattern: 'rmsError = ([-+.0-9eE]+)'
pareto: rmsError
