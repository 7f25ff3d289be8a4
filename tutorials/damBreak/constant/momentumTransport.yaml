# constant/momentumTransport.yaml -- the viscous closure of eq (22).
#   inviscid   no viscous term
#   constant   constant kinematic viscosity: nu of transportProperties, or `nu` given here
model: constant
