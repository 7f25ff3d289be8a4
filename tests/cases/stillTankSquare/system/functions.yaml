# postProcessing/still/0/still.csv, a row every 10 steps (docs/functionObjects-pressure.md)
functions:
  still:
    type: stillWater   # maxSpeed, speedRatio, bottomError, rmsError, profileRms
    depth: 0.2         # the water's depth [m]
    executeInterval: 10
