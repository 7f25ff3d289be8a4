# system/mpsSchemes.yaml -- discretisation of the MPS operators (read by every application).
# l0 [m]: 100 x 100 particles (docs/validation-taylorGreen.md also runs 0.02 and 0.005 m).
particleSpacing: 0.01

# The dam-break tutorial's numerics (docs/numerics-kernels.md, "Kernels"), on the square lattice
# (periodic axes need it).
kernel: KF5

effectiveRadius:
  numberDensity: 2.1   # eq (3)
  gradient: 2.1        # eqs (6)-(7)
  laplacian: 3.1       # eq (8): viscosity and pressure Poisson equation

# Pressure gradient: standard (eq 6) | minimumPressure | CMPS (eq 7, Khayyer & Gotoh 2008), with
# Khayyer & Gotoh's (2011) corrective matrix (gradientCorrection: false | true). The corrected
# standard gradient with Lind's shifting is the best of the 36 settings of
# system/studySchemes.yaml here (docs/validation-taylorGreen.md); CMPS does not run this flow.
gradient: standard
gradientCorrection: true
# eq (8)'s Laplacian (pressure matrix, viscous term): standard | higherOrder (Khayyer & Gotoh
# 2010, KF5 in 2D; docs/numerics-operators.md); standard: HL loses more energy here.
laplacian: standard

# The fluid fills the periodic box: no particle is on a free surface (docs/numerics-pressure.md).
freeSurface: none

collision: {enabled: false}

# Particle shifting after each step: none | Xu | Lind (docs/numerics-shifting.md). Without
# shifting the particles bunch along the vortices' stretching lines and the run stops by 0.25 s
# (docs/validation-taylorGreen.md).
shifting: Lind
