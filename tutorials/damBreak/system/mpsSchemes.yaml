# system/mpsSchemes.yaml -- discretisation of the MPS operators (read by every application).
# Every key is checked: a misspelt key is an error, never a silent default.

# Initial particle spacing l0 [m] (the paper's "dr"). The column is 0.146 m wide: 20 particles
# across. The paper used 0.016 m (about 9 across); halve this value for 40 across.
particleSpacing: 0.0073

# Weight function, one of Table 1 of the paper (docs/numerics-kernels.md, "Kernels"):
#   KF1 (gaussian)  KF2 (quartic spline)  KF3 (Belytschko quartic)  KF4 (Koshizuka-Oka piecewise
#   quadratic)  KF5 (Koshizuka-Oka rational re/r - 1)  KF6 (Shao-Lo cubic spline)
# A kernel with coefficients is written as a dictionary, e.g. { type: KF1, alpha: 0.3333 }.
kernel: KF5

# Effective radii re in particle spacings, one per operator (Koshizuka-lab sample values).
# The tank's dummy layers are sized from the largest one.
effectiveRadius:
  numberDensity: 2.1   # eq (3): number density and free-surface detection
  gradient: 2.1        # eqs (6)-(7): pressure gradient
  laplacian: 3.1       # eq (8): viscosity and pressure Poisson equation

# Pressure gradient: standard (eq 6) | minimumPressure (Koshizuka, Nobe & Oka 1998) |
# CMPS (eq 7, Khayyer & Gotoh 2008: pairwise antisymmetric, conserves momentum). Default minimumPressure;
# this case uses minimumPressure, with which it runs stably to 1 s (docs/validation-damBreak.md).
gradient: minimumPressure
# Khayyer & Gotoh's (2011) corrective matrix around the gradient: false | true
# (docs/numerics-operators.md, "Gradient correction"); off: it did not lower the impact noise.
gradientCorrection: false
# eq (8)'s Laplacian (pressure matrix, viscous term): standard | higherOrder (Khayyer & Gotoh
# 2010, KF5 in 2D; docs/numerics-operators.md); standard: HL left the impact noise as it was.
laplacian: standard

# Free-surface particles (p = 0, Dirichlet): number density below beta n0 (Koshizuka & Oka 1996).
freeSurface: {criterion: numberDensity, beta: 0.97}

# Collision of particles closer than `distance` spacings (Lee et al. 2011); a numerical repair
# against clustering, off by default; needed here at the wall impact (docs/validation-damBreak.md).
collision: {enabled: true, distance: 0.5, restitution: 0.2}

# Particle shifting after each step: none | Xu | Lind (docs/numerics-shifting.md); none: no
# scheme has yet lowered both probes' impact noise (docs/validation-damBreak.md, "Impact pressure").
shifting: none
