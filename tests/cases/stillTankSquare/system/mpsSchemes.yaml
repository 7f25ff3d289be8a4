# The dam-break tutorial's numerics (square lattice, KF5 at 2.1 / 2.1 / 3.1 l0, minimumPressure,
# collisions); system/studyStabilising.yaml sweeps the stabilising options on it.
particleSpacing: 0.01
kernel: KF5
effectiveRadius: {numberDensity: 2.1, gradient: 2.1, laplacian: 3.1}
gradient: minimumPressure
gradientCorrection: false
laplacian: standard
collision: {enabled: true, distance: 0.5, restitution: 0.2}
shifting: none
