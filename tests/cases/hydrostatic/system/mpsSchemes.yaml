# Hydrostatic tank: a still water column that must stay still (regression test case).
particleSpacing: 0.01
kernel: KF5
# Every radius 3.1 l0: with the variational projection the quietest of 2.1, 2.5, 2.7, 3.1 and
# 3.5 (docs/validation.md, "Hydrostatic tank": the bounds met once settled).
effectiveRadius: {numberDensity: 3.1, gradient: 3.1, laplacian: 3.1}
gradient: minimumPressure
collision: {enabled: true}
