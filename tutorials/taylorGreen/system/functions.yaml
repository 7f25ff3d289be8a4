# system/functions.yaml -- measurements taken while the solver runs; each writes
# postProcessing/<name>/<startTime>/<name>.csv (docs/functionObjects.md)
functions:
  vortex:
    type: taylorGreen        # kinetic energy, velocity and pressure against the exact vortex
    velocity: 1.0            # U [m/s], as generated
    wavelength: 1.0          # L [m]
    plot: {y: [energyError, velocityError], title: Taylor-Green vortex against the exact solution}
