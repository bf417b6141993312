// The solar wind seen by the E-sail engines: ves::SolarWind::sample(t) -> density and velocity
// in SI units and in the Sun-spacecraft frame (docs/architecture.md "Frames and units": +x
// anti-sunward, +z ecliptic north), t in seconds since the start epoch (options yyyymmdd, hhmm,
// UTC).
//
// Implementations: ConstantSolarWind (realsw=false: nSW, vSW along +x) and OmniSolarWind
// (realsw=true: OMNI 1-min data, gaps filled statistically, linear interpolation between the
// minutes, a stationary statistical extension after the data's end). Both apply the seed's
// options r_AU (density scaled by 1/r_AU^2, speed kept: the wind's speed is nearly constant with
// distance while its density falls as the inverse square) and SWangle (the wind direction turned
// about +z by SWangle degrees, positive from +x toward +y).
#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "environment/gap_fill.hpp"
#include "environment/solar_wind_series.hpp"
#include "physics/common/vec3.hpp"

namespace ves {

struct SolarWindSample {
  double density_m3 = 0.0;           // proton (= electron) density [1/m^3]
  Vec3 velocity_m_s = Vec3::Zero();  // flow velocity, Sun-spacecraft frame [m/s]
  bool filled = false;  // true where the value is not measured (gap filled or extension)
};

class SolarWind {
 public:
  virtual ~SolarWind() = default;
  // The wind at t_s seconds after the start epoch. Throws std::invalid_argument for a
  // non-finite t_s (and OmniSolarWind std::out_of_range before its first data minute).
  virtual SolarWindSample sample(double t_s) const = 0;
  // One line for logs and output headers, e.g. "constant solar wind (realsw=false): ...".
  virtual std::string description() const = 0;
};

// r_AU and SWangle, shared by the implementations.
class SolarWindGeometry {
 public:
  SolarWindGeometry(double r_AU, double swangle_deg);  // throws std::invalid_argument if r_AU <= 0
  // Density scaled by 1/r_AU^2, velocity turned about +z by SWangle.
  SolarWindSample apply(double density_1au_m3, const Vec3& velocity_m_s, bool filled) const;
  double r_AU() const { return r_AU_; }
  double swangle_deg() const { return swangle_deg_; }

 private:
  double r_AU_ = 1.0, swangle_deg_ = 0.0;
  double density_scale_ = 1.0, cos_angle_ = 1.0, sin_angle_ = 0.0;
};

class ConstantSolarWind : public SolarWind {
 public:
  // nSW_m3 > 0 [1/m^3] and vSW_m_s >= 0 [m/s] at 1 au, flowing along +x before SWangle.
  ConstantSolarWind(double nSW_m3, double vSW_m_s, double r_AU = 1.0, double swangle_deg = 0.0);
  SolarWindSample sample(double t_s) const override;
  std::string description() const override;

 private:
  double nSW_m3_, vSW_m_s_;
  SolarWindGeometry geometry_;
};

// One point of the series as the viewer's history panel shows it (r_AU applied).
struct SolarWindHistoryPoint {
  double t_s = 0.0;         // seconds since the start epoch
  double density_m3 = 0.0;  // [1/m^3]
  double speed_m_s = 0.0;   // [m/s]
  bool filled = false;      // gap (filled), missing year or extension: drawn greyed
};

class OmniSolarWind : public SolarWind {
 public:
  // `series` from build_solar_wind_series (gaps not yet filled: they are filled here with
  // `fill`), `start_minute` the unix minute of t = 0, which must lie inside the series.
  OmniSolarWind(SolarWindSeries series, std::int64_t start_minute, double r_AU, double swangle_deg,
                const GapFillOptions& fill = GapFillOptions(), std::string source = "OMNI");
  SolarWindSample sample(double t_s) const override;
  std::string description() const override;

  // The filled series at 1 au (flags tell the original gaps), and where t = 0 lies in it.
  const SolarWindSeries& series() const { return series_; }
  std::int64_t start_minute() const { return start_minute_; }
  const GapFillReport& fill_report() const { return report_; }
  // Minute samples with t_begin_s <= t <= t_end_s (the extension included), r_AU applied.
  std::vector<SolarWindHistoryPoint> history(double t_begin_s, double t_end_s) const;

 private:
  struct MinuteValue {
    double density_m3;
    Vec3 velocity_m_s;
    bool filled;
  };
  MinuteValue minute_value(std::int64_t unix_minute) const;

  SolarWindSeries series_;
  GapFillReport report_;
  std::unique_ptr<SolarWindExtension> extension_;
  std::int64_t start_minute_ = 0;
  SolarWindGeometry geometry_;
  std::string source_;
};

// --- options and data files ---------------------------------------------------------------------

// The seed's solar wind options (Table 1) plus where the data lives.
struct SolarWindOptions {
  bool realsw = true;               // real (OMNI) solar wind or constant nSW, vSW
  long yyyymmdd = 20000101;         // start date (UTC)
  long hhmm = 0;                    // start time (UTC)
  double nSW_m3 = 7.3e6;            // constant density [1/m^3] (realsw=false)
  double vSW_m_s = 400e3;           // constant speed [m/s] (realsw=false)
  double r_AU = 1.0;                // solar distance [au]
  double swangle_deg = 0.0;         // SWangle [deg]
  std::string omni_dir;             // data folder; empty: $VES_OMNI_DIR, else default_omni_dir()
  double duration_s = 0.0;          // run length: the years it spans must be present; <= 0: the
                                    //   start year and the consecutive years present after it
  bool fill_missing_years = false;  // fill absent years statistically instead of stopping
  std::uint64_t seed = 1;           // gap filling seed
};

// Thrown when realsw=true and the needed yearly files are absent; the message says which years to
// download, where, and how.
class SolarWindDataMissing : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// $XDG_DATA_HOME/vesvision/omni, else $HOME/.local/share/vesvision/omni (also the download
// script's default).
std::string default_omni_dir();
// The data folder: `option` if not empty, else $VES_OMNI_DIR if set, else default_omni_dir().
std::string resolve_omni_dir(const std::string& option);
// `dir` as descriptions show it (no absolute path of this machine): as given when relative,
// relative to the working directory when inside it, else ".../<folder name>".
std::string omni_dir_label(const std::string& dir);
// The files holding `year` in `dir`: omni_minYYYY.asc if present, else the monthly CSV exports
// OMNI_HIGH_RES_1min_YYYYMM.csv found (sorted); empty if none.
std::vector<std::string> omni_files_for_year(const std::string& dir, int year);

// ConstantSolarWind or OmniSolarWind from the options (throws SolarWindDataMissing, see above,
// and std::invalid_argument for bad option values).
std::unique_ptr<SolarWind> make_solar_wind(const SolarWindOptions& options);

}  // namespace ves
