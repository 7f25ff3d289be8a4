# system/functions.yaml -- measurements taken while the solver runs; each writes
# postProcessing/<name>/<startTime>/<name>.csv
functions:
  surgeFront:
    type: surgeFront
  freeSurface:
    type: freeSurfaceCount
