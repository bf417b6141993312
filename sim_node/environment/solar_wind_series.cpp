// Merging OMNI records into a continuous minute series (see solar_wind_series.hpp).
#include "environment/solar_wind_series.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace ves {

Vec3 SolarWindSeries::velocity_m_s(std::size_t i) const {
  const double uy = dir_y[i];
  const double uz = dir_z[i];
  const double ux = std::sqrt(std::max(0.0, 1.0 - uy * uy - uz * uz));
  const double speed = speed_m_s[i];
  return Vec3(speed * ux, speed * uy, speed * uz);
}

SolarWindSeries build_solar_wind_series(const std::vector<OmniRecord>& records) {
  if (records.empty()) {
    throw std::invalid_argument(
        "build_solar_wind_series: no records (empty or missing data files)");
  }
  // Stable order by minute, so that among duplicates the later record comes later.
  std::vector<std::size_t> order(records.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return records[a].unix_minute < records[b].unix_minute;
  });
  const std::int64_t first = records[order.front()].unix_minute;
  const std::int64_t last = records[order.back()].unix_minute;
  const std::size_t count = static_cast<std::size_t>(last - first + 1);
  if (count > 200u * 527040u) {
    throw std::invalid_argument("build_solar_wind_series: records span " + std::to_string(count) +
                                " minutes (over 200 years): wrong time stamps?");
  }

  constexpr float kNaNf = std::numeric_limits<float>::quiet_NaN();
  SolarWindSeries series;
  series.start_minute = first;
  series.density_m3.assign(count, kNaNf);
  series.speed_m_s.assign(count, kNaNf);
  series.dir_y.assign(count, kNaNf);
  series.dir_z.assign(count, kNaNf);
  series.flags.assign(count, kBeyondData);

  for (std::size_t k : order) {
    const OmniRecord& r = records[k];
    const std::size_t i = static_cast<std::size_t>(r.unix_minute - first);
    series.flags[i] = 0;  // some file covers this minute
    if (std::isfinite(r.density_m3) && r.density_m3 > 0.0) {
      series.density_m3[i] = static_cast<float>(r.density_m3);
    }
    const bool have_vector =
        std::isfinite(r.vx_gse_m_s) && std::isfinite(r.vy_gse_m_s) && std::isfinite(r.vz_gse_m_s);
    // GSE -> Sun-spacecraft frame: (-Vx, -Vy, Vz).
    const double vx = -r.vx_gse_m_s, vy = -r.vy_gse_m_s, vz = r.vz_gse_m_s;
    const double vector_norm = have_vector ? std::sqrt(vx * vx + vy * vy + vz * vz) : 0.0;
    double speed = r.speed_m_s;
    if (!(std::isfinite(speed) && speed > 0.0))
      speed = vector_norm > 0.0 ? vector_norm : std::numeric_limits<double>::quiet_NaN();
    if (std::isfinite(speed)) {
      series.speed_m_s[i] = static_cast<float>(speed);
      // Direction from the vector when present, radial otherwise.
      series.dir_y[i] = vector_norm > 0.0 ? static_cast<float>(vy / vector_norm) : 0.0f;
      series.dir_z[i] = vector_norm > 0.0 ? static_cast<float>(vz / vector_norm) : 0.0f;
    }
  }
  return series;
}

}  // namespace ves
