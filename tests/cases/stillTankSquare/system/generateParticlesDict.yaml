# A still tank on the square lattice (the stabilised-MPS issue's accuracy case, "still tank on the
# square lattice, 10 s"): water 0.2 m deep in a tank 0.2 m wide, at rest with the hydrostatic
# pressure. docs/validation-still-water.md, "The square lattice over 10 s".
tank: {min: [0, 0], max: [0.2, 0.3]}
fluid:
  - {name: water, min: [0, 0], max: [0.2, 0.2], pressure: hydrostatic}
