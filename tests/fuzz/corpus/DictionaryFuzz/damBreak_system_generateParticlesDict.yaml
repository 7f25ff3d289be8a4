# system/generateParticlesDict.yaml -- initial particles, read by mpsGenerateParticles.
# Koshizuka & Oka (1996) dam break: a water column L = 0.146 m wide and 2L = 0.292 m high at the
# left wall of a tank 4L = 0.584 m wide and 4L high (geometry of the experiment; see
# validation/README.md). Lengths in metres; the particle spacing is in system/mpsSchemes.yaml.

tank:
  min: [0.0, 0.0]         # inner lower-left corner: the fluid-side faces of the walls
  max: [0.584, 0.584]     # inner upper-right corner; must be whole spacings from min
  openTop: true           # no lid (default true)
  wallLayers: 2           # wall particles: in the pressure equation (default 2)
  dummyLayers: auto       # ghost layers behind them; auto = enough for the largest effective radius

fluid:
  - name: waterColumn
    type: box             # axis-aligned box (default)
    min: [0.0, 0.0]
    max: [0.146, 0.292]
    velocity: [0.0, 0.0]  # initial velocity [m/s] (default 0)
    pressure: hydrostatic # initial pressure: hydrostatic (default) | zero
