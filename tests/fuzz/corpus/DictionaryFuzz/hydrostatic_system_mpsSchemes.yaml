# Hydrostatic tank: a still water column that must stay still (regression test case).
particleSpacing: 0.01
kernel: KF5
effectiveRadius: {numberDensity: 2.1, gradient: 2.1, laplacian: 3.1}
gradient: minimumPressure
collision: {enabled: true}
