# 3 s: the generated square lattice rearranges for 1.5-2.5 s before the water is still
# (docs/validation.md, "Hydrostatic tank"); the stillWater rows after that are the test's.
endTime: 3.0
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeInterval: 0.5
logInterval: 200
