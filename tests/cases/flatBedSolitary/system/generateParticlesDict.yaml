# A solitary wave on a flat bed (the stabilised-MPS issue's accuracy case): A/D = 0.2 (A = 0.02 m,
# D = 0.1 m, the flat-bed regression test's wave), started as the third-order wave at x = 0.7 m in
# a tank 3 m long, so that it travels 10 D = 1 m before the far wall's reflection reaches it.
# docs/validation-runup.md, "Ten depths on a flat bed". The numerics are the run-up tutorial's.
tank: {min: [0, 0], max: [3.0, 0.2], openTop: true}
fluid:
  - name: water
    min: [0, 0]
    max: [3.0, 0.1]
    pressure: hydrostatic
    solitaryWave: {amplitude: 0.02, crest: 0.7, theory: thirdOrder}
