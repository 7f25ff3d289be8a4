# system/generateParticlesDict.yaml -- initial particles, read by mpsGenerateParticles.
# The Taylor-Green vortex (Taylor & Green 1937): a periodic square L = 1 m on a side filled with
# fluid, no walls, started as the exact solution with U = 1 m/s,
#   u = -U cos(2 pi x / L) sin(2 pi y / L),  v = U sin(2 pi x / L) cos(2 pi y / L),
#   p = -rho U^2 / 4 (cos(4 pi x / L) + cos(4 pi y / L)).
# With nu = 0.01 m^2/s (constant/transportProperties.yaml), Re = U L / nu = 100: the kinetic
# energy decays as exp(-16 pi^2 t / Re). Lengths in metres; the spacing: system/mpsSchemes.yaml.

tank:
  min: [0.0, 0.0]
  max: [1.0, 1.0]         # whole spacings from min along both axes: the lattice continues
  periodic: [x, y]        # across both seams; no walls, no bed, no top

fluid:
  - name: water
    min: [0.0, 0.0]
    max: [1.0, 1.0]
    pressure: zero        # no gravity: the pressure is the vortex's
    taylorGreen:
      velocity: 1.0       # U [m/s]
      wavelength: 1.0     # L [m]: one vortex pair along each axis
