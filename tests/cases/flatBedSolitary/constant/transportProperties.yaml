# constant/transportProperties.yaml -- fluid properties and gravity (SI units).
rho: 1000.0          # density [kg/m^3]
nu: 1.0e-6           # kinematic viscosity [m^2/s] (water at 20 C)
g: [0.0, -9.81]      # gravity [m/s^2]
