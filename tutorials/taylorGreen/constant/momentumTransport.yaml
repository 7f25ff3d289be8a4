# constant/momentumTransport.yaml -- the viscous closure of eq (22): the vortex's decay is the
# viscous term's, nu of constant/transportProperties.yaml.
#   inviscid | constant | mixingLength | kEpsilon (docs/numerics-closures.md)
model: constant
