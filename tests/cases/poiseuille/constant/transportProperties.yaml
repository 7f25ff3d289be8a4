# nu = 1e-4 m^2/s and g_x = 0.05 m/s^2 over H = 0.02 m: u_max = g H^2/(8 nu) = 0.025 m/s,
# Re = u_max H / nu = 5, H^2/nu = 4 s.
rho: 1000
nu: 1.0e-4
g: [0.05, 0]
