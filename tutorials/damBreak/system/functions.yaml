# system/functions.yaml -- measurements taken while the solver runs; each writes
# postProcessing/<name>/<startTime>/<name>.csv
functions:
  surgeFront:
    type: surgeFront
  freeSurface:
    type: freeSurfaceCount
  probes:
    type: pressureProbes
    probes:                  # [x, y] in metres; impact pressure on the right wall
      rightWallBottom: [0.584, 0.0073]
      rightWallMid: [0.584, 0.073]
