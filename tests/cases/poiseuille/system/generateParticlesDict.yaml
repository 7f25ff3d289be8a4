# Plane Poiseuille flow (regression test case, tests/regression/PoiseuilleTest.cpp): a channel
# H = 20 spacings high between two walls, periodic along x over 10 spacings (no walls at its
# ends), driven by the body force g_x of constant/transportProperties.yaml; the water starts at
# rest.
tank:
  min: [0.0, 0.0]
  max: [0.01, 0.02]
  periodic: [x]
  openTop: false
fluid:
  - {name: water, min: [0.0, 0.0], max: [0.01, 0.02], pressure: zero}
