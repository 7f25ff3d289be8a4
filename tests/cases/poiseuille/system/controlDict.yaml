# From rest to t = H^2/nu = 4 s: the start's slowest mode decays as exp(-pi^2 nu t / H^2), to
# 2e-4 of u_max by then (steady for the test's 3%). dt grows to the viscous limit (about 3 ms).
endTime: 4.0
deltaT: 1.0e-3
writeInterval: 1.0
logInterval: 500
