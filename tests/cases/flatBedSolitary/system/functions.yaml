# postProcessing/wave/0/wave.csv: eq (34) fitted to the surface at every step
# (docs/functionObjects-waves.md)
functions:
  wave:
    type: solitaryWaveFit
    level: 0.1               # the still-water level [m]
    from: 0
    to: 3.0
