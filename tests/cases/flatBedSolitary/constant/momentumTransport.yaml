# Water's viscosity (constant/transportProperties.yaml): at this scale the wave's viscous decay is
# far below what the targets resolve.
model: constant
