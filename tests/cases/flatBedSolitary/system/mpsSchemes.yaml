# system/mpsSchemes.yaml -- discretisation of the MPS operators (read by every application).
# l0 [m]: 21 particles over the depth, 9 under the wave's crest (the paper does not give its
# spacing; Monaghan & Kos used 12000 SPH particles). Every length of the tank is a whole number
# of 0.01 and 0.005 m.
particleSpacing: 0.005

# The hexagonal lattice with the cubic spline at 2.1 l0 (docs/validation-stability.md, "Still water
# against a travelling wave", tutorials/solitaryWaveRunup/latticeSweep): of the settings measured
# it is the one that carries the wave, 92% of its height and its length over 0.35 s on a flat bed,
# its water moving over the whole depth. Its top row drifts in still water (up to 8% of
# sqrt(g D)); for water that must stay still see README ("Water that must stay still").
lattice: hexagonal

# Weight function (docs/numerics-kernels.md, "Kernels"): KF1 .. KF6 of Table 1 of the paper.
kernel: KF6

effectiveRadius:
  numberDensity: 2.1   # eq (3); also the variational projection's constraint
  gradient: 2.1        # eqs (6)-(7); here the mixed source's divergence
  laplacian: 2.1       # eq (8): viscosity and the projection's regularisation

# minimumPressure (Koshizuka, Nobe & Oka 1998): stable at the impacts of this case as in the
# dam break (docs/validation-damBreak.md, "Stability of the settings").
gradient: minimumPressure

freeSurface: {criterion: numberDensity, beta: 0.97}

collision: {enabled: true, distance: 0.5, restitution: 0.2}
