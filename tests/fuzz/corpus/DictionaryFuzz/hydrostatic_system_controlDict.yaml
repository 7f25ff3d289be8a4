endTime: 1.0
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeInterval: 0.5
logInterval: 200
