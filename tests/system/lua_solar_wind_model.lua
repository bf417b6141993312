-- vesGetSolarWind from the sim_node options: prints the wind at t = 0 and stops.
local n, v = vesGetSolarWind(0)
print(string.format("solar wind n = %.6g 1/m^3, v = (%.6g, %.6g, %.6g) m/s", n, v[1], v[2], v[3]))
vesSetParams({tmax = 1})
