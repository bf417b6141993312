// Solar wind implementations and the data-folder logic (see solar_wind.hpp).
#include "environment/solar_wind.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "environment/omni_reader.hpp"
#include "environment/solar_wind_epoch.hpp"

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string number(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

void check_finite_time(const char* where, double t_s) {
  if (!std::isfinite(t_s)) {
    throw std::invalid_argument(std::string(where) + ": time t_s = " + number(t_s) +
                                " is not finite");
  }
}

}  // namespace

// --- geometry -----------------------------------------------------------------------------------

SolarWindGeometry::SolarWindGeometry(double r_AU, double swangle_deg)
    : r_AU_(r_AU), swangle_deg_(swangle_deg) {
  if (!(std::isfinite(r_AU) && r_AU > 0.0)) {
    throw std::invalid_argument("SolarWindGeometry: r_AU = " + number(r_AU) +
                                " must be a positive solar distance in au");
  }
  if (!std::isfinite(swangle_deg)) {
    throw std::invalid_argument("SolarWindGeometry: SWangle = " + number(swangle_deg) +
                                " deg is not finite");
  }
  density_scale_ = 1.0 / (r_AU * r_AU);
  const double angle = swangle_deg * kPi / 180.0;
  cos_angle_ = std::cos(angle);
  sin_angle_ = std::sin(angle);
}

SolarWindSample SolarWindGeometry::apply(double density_1au_m3, const Vec3& velocity_m_s,
                                         bool filled) const {
  SolarWindSample sample;
  sample.density_m3 = density_1au_m3 * density_scale_;
  // Rotation about +z: positive SWangle turns +x toward +y.
  sample.velocity_m_s =
      Vec3(cos_angle_ * velocity_m_s.x() - sin_angle_ * velocity_m_s.y(),
           sin_angle_ * velocity_m_s.x() + cos_angle_ * velocity_m_s.y(), velocity_m_s.z());
  sample.filled = filled;
  return sample;
}

// --- constant -----------------------------------------------------------------------------------

ConstantSolarWind::ConstantSolarWind(double nSW_m3, double vSW_m_s, double r_AU, double swangle_deg)
    : nSW_m3_(nSW_m3), vSW_m_s_(vSW_m_s), geometry_(r_AU, swangle_deg) {
  if (!(std::isfinite(nSW_m3) && nSW_m3 > 0.0)) {
    throw std::invalid_argument("ConstantSolarWind: nSW = " + number(nSW_m3) +
                                " must be a positive density in 1/m^3 (e.g. 7.3e6)");
  }
  if (!(std::isfinite(vSW_m_s) && vSW_m_s >= 0.0)) {
    throw std::invalid_argument("ConstantSolarWind: vSW = " + number(vSW_m_s) +
                                " must be a non-negative speed in m/s (e.g. 400e3)");
  }
}

SolarWindSample ConstantSolarWind::sample(double t_s) const {
  check_finite_time("ConstantSolarWind::sample", t_s);
  return geometry_.apply(nSW_m3_, Vec3(vSW_m_s_, 0.0, 0.0), false);
}

std::string ConstantSolarWind::description() const {
  return "constant solar wind (realsw=false): n = " + number(nSW_m3_) +
         " 1/m^3, v = " + number(vSW_m_s_ / 1e3) +
         " km/s at 1 au, r_AU = " + number(geometry_.r_AU()) +
         ", SWangle = " + number(geometry_.swangle_deg()) + " deg";
}

// --- OMNI ---------------------------------------------------------------------------------------

OmniSolarWind::OmniSolarWind(SolarWindSeries series, std::int64_t start_minute, double r_AU,
                             double swangle_deg, const GapFillOptions& fill, std::string source)
    : series_(std::move(series)),
      start_minute_(start_minute),
      geometry_(r_AU, swangle_deg),
      source_(std::move(source)) {
  if (series_.size() == 0) throw std::invalid_argument("OmniSolarWind: empty series");
  if (start_minute < series_.start_minute || start_minute >= series_.end_minute()) {
    throw std::invalid_argument(
        "OmniSolarWind: the start epoch " + format_unix_minute(start_minute) +
        " UTC lies outside the data, which covers " + format_unix_minute(series_.start_minute) +
        " to " + format_unix_minute(series_.end_minute() - 1) + " UTC");
  }
  report_ = fill_solar_wind_gaps(series_, fill);
  extension_ = std::make_unique<SolarWindExtension>(series_, fill);
}

OmniSolarWind::MinuteValue OmniSolarWind::minute_value(std::int64_t unix_minute) const {
  if (unix_minute < series_.start_minute) {
    throw std::out_of_range("OmniSolarWind::sample: " + format_unix_minute(unix_minute) +
                            " UTC is before the first data minute " +
                            format_unix_minute(series_.start_minute) + " UTC");
  }
  if (unix_minute < series_.end_minute()) {
    const std::size_t i = static_cast<std::size_t>(unix_minute - series_.start_minute);
    return {series_.density_m3[i], series_.velocity_m_s(i), series_.filled(i)};
  }
  const std::array<double, 4> x = extension_->channels_at(unix_minute);
  const double speed = std::exp(x[1]);
  const double uy = std::clamp(x[2], -1.0, 1.0), uz = std::clamp(x[3], -1.0, 1.0);
  const double ux = std::sqrt(std::max(0.0, 1.0 - uy * uy - uz * uz));
  return {std::exp(x[0]), Vec3(speed * ux, speed * uy, speed * uz), true};
}

SolarWindSample OmniSolarWind::sample(double t_s) const {
  check_finite_time("OmniSolarWind::sample", t_s);
  // Position on the minute grid: whole minutes from the series start plus a fraction.
  const double minutes = t_s / 60.0;
  const double whole = std::floor(minutes);
  const double fraction = minutes - whole;
  if (std::fabs(whole) > 9.0e15) {
    throw std::invalid_argument("OmniSolarWind::sample: t_s = " + number(t_s) + " is out of range");
  }
  const std::int64_t minute = start_minute_ + static_cast<std::int64_t>(whole);
  const MinuteValue a = minute_value(minute);
  if (fraction == 0.0) return geometry_.apply(a.density_m3, a.velocity_m_s, a.filled);
  // Linear interpolation between the two minutes.
  const MinuteValue b = minute_value(minute + 1);
  const double density = a.density_m3 + fraction * (b.density_m3 - a.density_m3);
  const Vec3 velocity = a.velocity_m_s + fraction * (b.velocity_m_s - a.velocity_m_s);
  return geometry_.apply(density, velocity, a.filled || b.filled);
}

std::vector<SolarWindHistoryPoint> OmniSolarWind::history(double t_begin_s, double t_end_s) const {
  check_finite_time("OmniSolarWind::history", t_begin_s);
  check_finite_time("OmniSolarWind::history", t_end_s);
  std::vector<SolarWindHistoryPoint> points;
  if (t_end_s < t_begin_s) return points;
  const std::int64_t first = std::max<std::int64_t>(
      start_minute_ + static_cast<std::int64_t>(std::ceil(t_begin_s / 60.0)), series_.start_minute);
  const std::int64_t last = start_minute_ + static_cast<std::int64_t>(std::floor(t_end_s / 60.0));
  for (std::int64_t minute = first; minute <= last; ++minute) {
    const MinuteValue value = minute_value(minute);
    const SolarWindSample s = geometry_.apply(value.density_m3, value.velocity_m_s, value.filled);
    points.push_back({static_cast<double>(minute - start_minute_) * 60.0, s.density_m3,
                      s.velocity_m_s.norm(), s.filled});
  }
  return points;
}

std::string OmniSolarWind::description() const {
  const double filled_percent = 100.0 *
                                static_cast<double>(std::max(report_.density_filled_samples,
                                                             report_.velocity_filled_samples)) /
                                static_cast<double>(series_.size());
  return "real solar wind (realsw=true) from " + source_ + ": data " +
         format_unix_minute(series_.start_minute) + " to " +
         format_unix_minute(series_.end_minute() - 1) + " UTC (" + number(filled_percent) +
         " % of minutes gap-filled; statistical extension after the end), start " +
         format_unix_minute(start_minute_) + " UTC, r_AU = " + number(geometry_.r_AU()) +
         ", SWangle = " + number(geometry_.swangle_deg()) + " deg";
}

// --- data folder and factory --------------------------------------------------------------------

std::string default_omni_dir() {
  const char* xdg = std::getenv("XDG_DATA_HOME");
  if (xdg != nullptr && xdg[0] != '\0') return std::string(xdg) + "/vesvision/omni";
  const char* home = std::getenv("HOME");
  if (home != nullptr && home[0] != '\0') return std::string(home) + "/.local/share/vesvision/omni";
  return "vesvision-omni";
}

std::string resolve_omni_dir(const std::string& option) {
  if (!option.empty()) return option;
  const char* env = std::getenv("VES_OMNI_DIR");
  if (env != nullptr && env[0] != '\0') return env;
  return default_omni_dir();
}

// The data folder as the description names it: as given when relative, relative to the working
// directory when inside it, else ".../<folder name>", so logs, output headers and the viewer's
// info panel never carry another machine's absolute (often temporary) path.
std::string omni_dir_label(const std::string& dir) {
  namespace fs = std::filesystem;
  const fs::path path = fs::path(dir).lexically_normal();
  if (path.is_relative()) return path.string();
  std::error_code error;
  const fs::path cwd = fs::current_path(error);
  if (!error) {
    const fs::path relative = path.lexically_relative(cwd);
    if (!relative.empty() && *relative.begin() != "..") return relative.string();
  }
  const fs::path name = path.has_filename() ? path.filename() : path.parent_path().filename();
  return name.empty() ? path.string() : ".../" + name.string();
}

std::vector<std::string> omni_files_for_year(const std::string& dir, int year) {
  namespace fs = std::filesystem;
  std::vector<std::string> files;
  const fs::path yearly = fs::path(dir) / ("omni_min" + std::to_string(year) + ".asc");
  std::error_code error;
  if (fs::is_regular_file(yearly, error)) return {yearly.string()};
  for (int month = 1; month <= 12; ++month) {
    char name[64];
    std::snprintf(name, sizeof name, "OMNI_HIGH_RES_1min_%04d%02d.csv", year, month);
    const fs::path monthly = fs::path(dir) / name;
    if (fs::is_regular_file(monthly, error)) files.push_back(monthly.string());
  }
  return files;
}

std::unique_ptr<SolarWind> make_solar_wind(const SolarWindOptions& options) {
  if (!options.realsw) {
    return std::make_unique<ConstantSolarWind>(options.nSW_m3, options.vSW_m_s, options.r_AU,
                                               options.swangle_deg);
  }
  const std::int64_t start = solar_wind_start_minute(options.yyyymmdd, options.hhmm);
  if (!std::isfinite(options.duration_s)) {
    throw std::invalid_argument("make_solar_wind: duration_s = " + number(options.duration_s) +
                                " is not finite");
  }
  const std::string dir = resolve_omni_dir(options.omni_dir);
  const int first_year = static_cast<int>(utc_from_unix_minute(start).year);
  int last_year = first_year;
  if (options.duration_s > 0.0) {
    const double end_minute = static_cast<double>(start) + std::ceil(options.duration_s / 60.0);
    last_year = static_cast<int>(utc_from_unix_minute(static_cast<std::int64_t>(end_minute)).year);
  } else {  // open-ended run: every consecutive year present after the start year
    while (!omni_files_for_year(dir, last_year + 1).empty()) ++last_year;
  }

  std::vector<std::string> files;
  std::vector<int> missing;
  for (int year = first_year; year <= last_year; ++year) {
    const std::vector<std::string> year_files = omni_files_for_year(dir, year);
    if (year_files.empty()) missing.push_back(year);
    files.insert(files.end(), year_files.begin(), year_files.end());
  }
  const bool start_year_missing = !missing.empty() && missing.front() == first_year;
  if (start_year_missing || (!missing.empty() && !options.fill_missing_years)) {
    std::string years;
    for (int year : missing) years += (years.empty() ? "" : " ") + std::to_string(year);
    std::string message =
        "realsw=true but no OMNI 1-minute solar wind data for " + years + " in the data folder '" +
        dir +
        "' (chosen by the option omni_dir, else the environment variable VES_OMNI_DIR, else " +
        default_omni_dir() + "). Download the yearly files (omni_minYYYY.asc, about 160 MB each, " +
        "from https://spdf.gsfc.nasa.gov/pub/data/omni/high_res_omni/) with\n    "
        "scripts/download-omni --dir '" +
        dir + "' " + years +
        "\nor point omni_dir / VES_OMNI_DIR at a folder that has them, or run with realsw=false "
        "(constant nSW, vSW)";
    if (!start_year_missing) {
      message += ", or set fill_missing_years=true to fill the missing years statistically";
    }
    throw SolarWindDataMissing(message + ".");
  }

  SolarWindSeries series = build_solar_wind_series(read_omni_files(files));
  GapFillOptions fill;
  fill.seed = options.seed;
  return std::make_unique<OmniSolarWind>(std::move(series), start, options.r_AU,
                                         options.swangle_deg, fill,
                                         "OMNI files in " + omni_dir_label(dir));
}

}  // namespace ves
