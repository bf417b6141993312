// The solar wind options of a run (seed Table 1: realsw, yyyymmdd, hhmm, nSW, vSW, r_AU,
// SWangle; omni_dir, fill_missing_years, seed) as the environment takes them; both engines'
// winds come from here (the bodies engine's vesGetSolarWind, the string engine's rig).
#pragma once

#include "environment/solar_wind.hpp"
#include "io/options.hpp"

namespace ves::app {

// duration_s is the run's tmax (the years the data must cover); the gap filling's seed is
// seed + 1 (the sensor noise uses seed itself).
SolarWindOptions run_solar_wind_options(const io::SimOptions& o);

}  // namespace ves::app
