#include "run_solar_wind.hpp"

namespace ves::app {

SolarWindOptions run_solar_wind_options(const io::SimOptions& o) {
  SolarWindOptions sw;
  sw.realsw = o.realsw;
  sw.yyyymmdd = o.yyyymmdd;
  sw.hhmm = o.hhmm;
  sw.nSW_m3 = o.nSW;
  sw.vSW_m_s = o.vSW;
  sw.r_AU = o.r_AU;
  sw.swangle_deg = o.SWangle;
  sw.omni_dir = o.omni_dir;
  sw.duration_s = o.tmax;
  sw.fill_missing_years = o.fill_missing_years;
  sw.seed = static_cast<std::uint64_t>(o.seed) + 1;
  return sw;
}

}  // namespace ves::app
