tank: {min: [0, 0], max: [0.2, 0.3]}
fluid:
  - {name: water, min: [0, 0], max: [0.2, 0.2], pressure: hydrostatic}
