# 10 s: the issue's still-tank time (ten times the hydrostatic case's settling second).
endTime: 10.0
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeInterval: 5.0
logInterval: 2000
