# YAML features the tutorials do not use: anchors, aliases, merge keys, flow style, block scalars.
base: &base { type: PCG, tolerance: 1.0e-8, maxIter: 1000 }
solver: *base
tuned:
  <<: *base
  tolerance: 1e-10
blocks:
  - { min: [0, 0], max: [0.5, 1.0] }
  - min: [0.6, 0]
    max: [1.2, 0.5]
    velocity: [0.0, -1.0, 0.0]
names: [KF1, KF5, "KF4", 'CMPS']
flags: [true, false, yes, no, ~, null]
text: |
  several
  lines
? [complex, key]
: value
number: 0x1F
