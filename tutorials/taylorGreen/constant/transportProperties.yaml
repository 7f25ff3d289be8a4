# constant/transportProperties.yaml -- fluid properties and gravity (SI units).
rho: 1000.0          # density [kg/m^3]
nu: 0.01             # kinematic viscosity [m^2/s]: Re = U L / nu = 100
g: [0.0, 0.0]        # no gravity: a fluid filling a periodic domain
