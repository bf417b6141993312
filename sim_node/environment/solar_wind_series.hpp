// The solar wind as a series on a grid of whole UTC minutes, in SI units and in the
// Sun-spacecraft frame of docs/architecture.md ("Frames and units"): +x anti-sunward,
// +z ecliptic north, so v = (-Vx_GSE, -Vy_GSE, Vz_GSE).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "physics/common/vec3.hpp"

namespace ves {

// One 1-minute record as read from a file; NaN marks a missing value (a fill value in the file).
struct OmniRecord {
  std::int64_t unix_minute = 0;  // start of the 1-min average, minutes since 1970-01-01T00:00Z
  double density_m3 = 0.0;       // proton density [1/m^3]
  double speed_m_s = 0.0;        // flow speed [m/s]
  double vx_gse_m_s = 0.0;       // flow velocity, GSE [m/s]; NaN when the file has no vector
  double vy_gse_m_s = 0.0;
  double vz_gse_m_s = 0.0;
};

// Bits of SolarWindSeries::flags.
enum SolarWindFillFlag : std::uint8_t {
  kDensityFilled = 1,   // density was missing in the data and was filled
  kVelocityFilled = 2,  // speed (and flow direction) was missing in the data and was filled
  kBeyondData = 4,      // the minute lies outside every data file (a missing year or the extension)
};

// A continuous 1-minute series. Before gap filling, missing values are NaN; after
// fill_solar_wind_gaps() every value is finite and `flags` says which ones were filled.
// Values are stored as float (7 significant digits, more than OMNI's 3-5) to halve the memory of
// multi-year series (13 years = 6.8 million minutes = 120 MB).
struct SolarWindSeries {
  std::int64_t start_minute = 0;    // unix minute of sample 0; sample i is start_minute + i
  std::vector<float> density_m3;    // proton density [1/m^3]
  std::vector<float> speed_m_s;     // flow speed [m/s]
  std::vector<float> dir_y;         // y and z components of the unit flow direction in the
  std::vector<float> dir_z;         //   Sun-spacecraft frame (0, 0 = radial flow) [-]
  std::vector<std::uint8_t> flags;  // SolarWindFillFlag bits

  std::size_t size() const { return speed_m_s.size(); }
  std::int64_t end_minute() const { return start_minute + static_cast<std::int64_t>(size()); }
  bool filled(std::size_t i) const { return (flags[i] & (kDensityFilled | kVelocityFilled)) != 0; }

  // Flow velocity [m/s] of sample i in the Sun-spacecraft frame; the x component is the positive
  // root of 1 - dir_y^2 - dir_z^2 (the wind always flows away from the Sun).
  Vec3 velocity_m_s(std::size_t i) const;
};

// Merges records (from one or several files, in any order) into one continuous series from the
// earliest to the latest minute. Minutes no record covers are missing (NaN) and flagged
// kBeyondData. Duplicate minutes (overlapping files): per quantity a real value beats a missing
// one, and among real values the record that comes later in `records` wins. A record with speed
// but no velocity vector flows radially; one with a vector but no speed takes |V| as the speed.
// A non-positive density is treated as missing. Throws std::invalid_argument if `records` is
// empty.
SolarWindSeries build_solar_wind_series(const std::vector<OmniRecord>& records);

}  // namespace ves
