# system/controlDict.yaml -- time control of mpsFoam (SI units).
# The paper's clock starts (t = 0) when the crest is halfway up the slope; this run starts with
# the wave 0.84 m left of the toe, and validation/table4 finds that moment in the run
# (postProcessing/crest) and reads Table 4 at 0, 0.82, 1.12, 1.27 and 1.57 s after it.
startFrom: startTime     # startTime | latestTime (continue from the last written time)
startTime: 0
endTime: 1.0             # [s]: the crest travels 10 D = 1 m in about 0.92 s
deltaT: 1.0e-4           # first time step [s]
adjustTimeStep: true     # Courant (eq 32) and viscous limits
maxCo: 0.2               # eq (32): dt |u|max / l0 <= maxCo
maxDeltaT: 1.0e-3        # [s]
writeInterval: 0.5       # [s]
logInterval: 200         # steps between log lines
reorderInterval: 20      # steps between sorts of the particles by cell (memory locality); 0: never
blowUp:
  maxNumberDensityRatio: 3.0
  domainMargin: 0.5
