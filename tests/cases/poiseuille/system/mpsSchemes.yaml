# Plane Poiseuille flow: the tutorials' radii and kernel; no collisions (nothing collides).
particleSpacing: 0.001
kernel: KF5
effectiveRadius: {numberDensity: 2.1, gradient: 2.1, laplacian: 3.1}
gradient: minimumPressure
