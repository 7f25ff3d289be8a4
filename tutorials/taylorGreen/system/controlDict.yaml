# system/controlDict.yaml -- time control of mpsFoam (SI units).
startFrom: startTime     # startTime | latestTime (continue from the last written time)
startTime: 0
endTime: 1.0             # [s]: the kinetic energy falls to exp(-16 pi^2 / 100) = 0.21 of its start
deltaT: 1.0e-3           # first time step [s]
adjustTimeStep: true     # Courant (eq 32) and viscous limits
maxCo: 0.2               # eq (32): dt |u|max / l0 <= maxCo
maxDeltaT: 2.0e-3        # [s]
writeInterval: 0.1       # [s] of simulated time between written times
logInterval: 100         # steps between log lines
reorderInterval: 20      # steps between sorts of the particles by cell (memory locality); 0: never
blowUp:
  maxNumberDensityRatio: 3.0   # fluid n/n0 above this: particles collapsed onto each other
  domainMargin: 0.5            # domain = initial particle bounds widened by 50% on every side
  outsideDomain: stop          # nothing can leave a periodic box: any is a failure
