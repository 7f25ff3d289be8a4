# 3 s: the generated square lattice rearranges for 1.5-2.5 s, and now and then later, before the
# water is still (docs/validation.md, "Hydrostatic tank"); StillTankBounds settles it for 5 s.
endTime: 3.0
deltaT: 1.0e-3
maxDeltaT: 1.0e-3
writeInterval: 0.5
logInterval: 200
