// The solar wind interface: constant and OMNI-based winds, r_AU and SWangle, interpolation,
// start epoch, the data-folder logic with its "what to download" error, and the download
// script's offline behaviour (--dry-run, --help, bad arguments, caching and checksums through a
// file:// mirror).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "environment/omni_reader.hpp"
#include "environment/solar_wind.hpp"
#include "environment/solar_wind_epoch.hpp"
#include "omni_test_util.hpp"

namespace ves {
namespace {

using test::hro_record;
using test::temp_dir;
using test::write_file;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(SolarWind, ConstantWindScalesWithDistanceAndTurnsWithSwAngle) {
  const ConstantSolarWind nominal(7.3e6, 400e3);
  const SolarWindSample s = nominal.sample(123.0);
  EXPECT_DOUBLE_EQ(s.density_m3, 7.3e6);
  EXPECT_DOUBLE_EQ(s.velocity_m_s.x(), 400e3);
  EXPECT_DOUBLE_EQ(s.velocity_m_s.y(), 0.0);
  EXPECT_FALSE(s.filled);
  EXPECT_NE(nominal.description().find("constant"), std::string::npos);

  const ConstantSolarWind far(7.3e6, 400e3, 2.0, 90.0);
  const SolarWindSample f = far.sample(0.0);
  EXPECT_DOUBLE_EQ(f.density_m3, 7.3e6 / 4.0);  // 1/r^2
  EXPECT_NEAR(f.velocity_m_s.x(), 0.0, 1e-9);   // speed kept, turned from +x to +y
  EXPECT_NEAR(f.velocity_m_s.y(), 400e3, 1e-9);
  EXPECT_NEAR(f.velocity_m_s.norm(), 400e3, 1e-9);
  const SolarWindSample g = ConstantSolarWind(1e6, 500e3, 1.0, 30.0).sample(0.0);
  EXPECT_NEAR(std::atan2(g.velocity_m_s.y(), g.velocity_m_s.x()) * 180.0 / M_PI, 30.0, 1e-12);

  EXPECT_THROW(ConstantSolarWind(-1.0, 400e3), std::invalid_argument);
  EXPECT_THROW(ConstantSolarWind(7.3e6, kNaN), std::invalid_argument);
  EXPECT_THROW(ConstantSolarWind(7.3e6, 400e3, 0.0), std::invalid_argument);
  EXPECT_THROW(nominal.sample(kNaN), std::invalid_argument);
}

// A three-day synthetic series with known values: speed 400 + minute/10 km/s, density 5 /cm^3,
// a 10-minute gap at minutes 100-109, flow 3 degrees off radial in GSE -y.
SolarWindSeries synthetic_series(std::int64_t start_minute) {
  std::vector<OmniRecord> records;
  for (int m = 0; m < 3 * 1440; ++m) {
    OmniRecord r;
    r.unix_minute = start_minute + m;
    const bool gap = m >= 100 && m < 110;
    r.speed_m_s = gap ? kNaN : (400.0 + 0.1 * m) * 1e3;
    r.density_m3 = gap ? kNaN : 5e6 * (1.0 + 0.2 * std::sin(m / 50.0));
    const double angle = 3.0 * M_PI / 180.0;
    r.vx_gse_m_s = gap ? kNaN : -std::cos(angle) * r.speed_m_s;
    r.vy_gse_m_s = gap ? kNaN : -std::sin(angle) * r.speed_m_s;
    r.vz_gse_m_s = gap ? kNaN : 0.0;
    records.push_back(r);
  }
  return build_solar_wind_series(records);
}

TEST(SolarWind, OmniWindInterpolatesBetweenMinutesAndFlagsGaps) {
  const std::int64_t epoch = solar_wind_start_minute(20010301, 0);
  const OmniSolarWind wind(synthetic_series(epoch), epoch + 60, 1.0, 0.0);
  // t = 0 is minute 60; at t = 90 s halfway between minutes 61 and 62.
  const SolarWindSample a = wind.sample(0.0);
  EXPECT_NEAR(a.velocity_m_s.norm(), 406e3, 0.05);
  EXPECT_FALSE(a.filled);
  const SolarWindSample half = wind.sample(90.0);
  EXPECT_NEAR(half.velocity_m_s.norm(), 406.15e3, 0.05);
  // GSE Vy < 0 (flow toward -y GSE) is +y in the Sun-spacecraft frame.
  EXPECT_NEAR(half.velocity_m_s.y() / half.velocity_m_s.norm(), std::sin(3.0 * M_PI / 180.0), 1e-6);
  const double n61 = 5e6 * (1.0 + 0.2 * std::sin(61 / 50.0)),
               n62 = 5e6 * (1.0 + 0.2 * std::sin(62 / 50.0));
  EXPECT_NEAR(half.density_m3, 0.5 * (n61 + n62), 1.0);
  // The gap (minutes 100-109 = t 2400..2940 s) is filled and flagged, joining the data.
  for (double t = 2400.0; t <= 2940.0; t += 60.0) {
    const SolarWindSample g = wind.sample(t);
    EXPECT_TRUE(g.filled);
    EXPECT_GT(g.velocity_m_s.norm(), 300e3);
    EXPECT_LT(g.velocity_m_s.norm(), 520e3);
  }
  EXPECT_TRUE(wind.sample(2370.0).filled);   // between minute 99 (real) and 100 (filled)
  EXPECT_FALSE(wind.sample(2340.0).filled);  // exactly minute 99
  // After the data: the statistical extension, flagged, continuous with the last minute.
  const double t_end = (3 * 1440 - 61) * 60.0;
  const SolarWindSample last = wind.sample(t_end), after = wind.sample(t_end + 60.0);
  EXPECT_FALSE(last.filled);
  EXPECT_TRUE(after.filled);
  EXPECT_LT(std::fabs(after.velocity_m_s.norm() - last.velocity_m_s.norm()), 20e3);
  EXPECT_TRUE(std::isfinite(wind.sample(20.0 * 365.25 * 86400.0).density_m3));  // 20 years on
  EXPECT_THROW(wind.sample(-3601.0 - 60.0), std::out_of_range);  // before the first minute

  // History for the viewer: one point a minute, gaps flagged.
  const auto history = wind.history(2340.0, 2400.0 + 600.0);
  ASSERT_EQ(history.size(), 12u);
  EXPECT_FALSE(history.front().filled);
  EXPECT_TRUE(history[1].filled);
  EXPECT_DOUBLE_EQ(history[1].t_s, 2400.0);
}

TEST(SolarWind, OmniWindAppliesDistanceAndAngle) {
  const std::int64_t epoch = solar_wind_start_minute(20010301, 0);
  const OmniSolarWind at1(synthetic_series(epoch), epoch, 1.0, 0.0);
  const OmniSolarWind at3(synthetic_series(epoch), epoch, 3.0, -10.0);
  const SolarWindSample a = at1.sample(600.0), b = at3.sample(600.0);
  EXPECT_NEAR(b.density_m3, a.density_m3 / 9.0, 1e-9 * a.density_m3);
  EXPECT_NEAR(b.velocity_m_s.norm(), a.velocity_m_s.norm(), 1e-6);
  const double turn = std::atan2(b.velocity_m_s.y(), b.velocity_m_s.x()) -
                      std::atan2(a.velocity_m_s.y(), a.velocity_m_s.x());
  EXPECT_NEAR(turn * 180.0 / M_PI, -10.0, 1e-9);
  EXPECT_THROW(OmniSolarWind(synthetic_series(epoch), epoch - 1, 1.0, 0.0), std::invalid_argument);
}

TEST(SolarWind, FactoryWithoutDataSaysWhatToDownloadAndWhere) {
  const auto dir = temp_dir("nodata");
  SolarWindOptions options;
  options.realsw = true;
  options.yyyymmdd = 20001231;
  options.hhmm = 1200;
  options.duration_s = 2.0 * 86400.0;  // runs into 2001
  options.omni_dir = dir.string();
  try {
    make_solar_wind(options);
    FAIL() << "no error without data";
  } catch (const SolarWindDataMissing& error) {
    const std::string message = error.what();
    for (const char* fragment :
         {"2000 2001", "download-omni", "VES_OMNI_DIR", "realsw=false", "spdf.gsfc.nasa.gov"}) {
      EXPECT_NE(message.find(fragment), std::string::npos) << fragment << " not in: " << message;
    }
    EXPECT_NE(message.find(dir.string()), std::string::npos);
  }
  // Constant wind needs no data.
  options.realsw = false;
  EXPECT_NE(make_solar_wind(options)->description().find("realsw=false"), std::string::npos);
}

TEST(SolarWind, FactoryReadsYearlyFilesFromTheDataFolder) {
  const auto dir = temp_dir("yearly");
  // A small file the test makes: 2 days of 2001 (day 1-2), real every minute but one.
  std::string text;
  for (int m = 0; m < 2 * 1440; ++m) {
    const double speed = m == 30 ? kNaN : 420.0 + 0.01 * m;
    text +=
        hro_record(2001, 1 + m / 1440, (m / 60) % 24, m % 60, speed, kNaN, kNaN, kNaN, 6.0) + "\n";
  }
  write_file(dir / "omni_min2001.asc", text);
  SolarWindOptions options;
  options.yyyymmdd = 20010101;
  options.hhmm = 10;
  options.omni_dir = dir.string();
  options.r_AU = 1.5;
  const auto wind = make_solar_wind(options);
  const SolarWindSample s = wind->sample(60.0);    // 00:11
  EXPECT_NEAR(s.velocity_m_s.x(), 420.1e3, 0.05);  // 420.11 written as F8.1
  EXPECT_NEAR(s.density_m3, 6e6 / 2.25, 1e-3);
  EXPECT_TRUE(wind->sample(20 * 60.0).filled);  // 00:30 was a fill value
  EXPECT_NE(wind->description().find("realsw=true"), std::string::npos);
  // The description names the folder without this machine's absolute (temporary) path.
  EXPECT_EQ(wind->description().find(dir.string()), std::string::npos) << wind->description();
  EXPECT_NE(wind->description().find("OMNI files in .../" + dir.filename().string()),
            std::string::npos)
      << wind->description();
  // A run into 2002 without that file stops, unless missing years may be filled.
  options.duration_s = 400.0 * 86400.0;
  EXPECT_THROW(make_solar_wind(options), SolarWindDataMissing);
  options.fill_missing_years = true;
  EXPECT_TRUE(std::isfinite(make_solar_wind(options)->sample(399.0 * 86400.0).density_m3));
  // The environment variable is the fallback folder.
  options.omni_dir.clear();
  options.duration_s = 0.0;
  setenv("VES_OMNI_DIR", dir.string().c_str(), 1);
  EXPECT_EQ(resolve_omni_dir(""), dir.string());
  EXPECT_NO_THROW(make_solar_wind(options));
  unsetenv("VES_OMNI_DIR");
}

TEST(SolarWind, RealData2020FromCsvExports) {
  const std::string dir = test::omni_data_dir() + "/2020";
  VES_REQUIRE_FILE(dir + "/OMNI_HIGH_RES_1min_202001.csv");
  SolarWindOptions options;
  options.yyyymmdd = 20200115;
  options.hhmm = 1203;
  options.omni_dir = dir;
  options.duration_s = 86400.0;
  const auto wind = make_solar_wind(options);
  const SolarWindSample s = wind->sample(0.0);  // 2020-01-15 12:03: 338.0 km/s, 8.94 /cm^3
  EXPECT_NEAR(s.velocity_m_s.x(), 338.0e3, 1e-6);
  EXPECT_NEAR(s.density_m3, 8.94e6, 1.0);
  EXPECT_FALSE(s.filled);
  EXPECT_TRUE(wind->sample(6 * 60.0).filled);  // 12:09 is missing in the CSV
}

// --- the download script -------------------------------------------------------------------------

struct ScriptRun {
  int status;
  std::string output;
};

ScriptRun run(const std::string& command) {
  ScriptRun result{-1, ""};
  FILE* pipe = popen((command + " 2>&1").c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.output += buffer.data();
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

const std::string kScript = std::string("bash ") + VES_SOURCE_DIR + "/scripts/download-omni";

TEST(DownloadOmniScript, DryRunHelpAndBadArguments) {
  const ScriptRun dry = run(kScript + " --dry-run --dir /tmp/ves_omni_dry 1999 2001-2002");
  EXPECT_EQ(dry.status, 0) << dry.output;
  for (const char* line : {"https://spdf.gsfc.nasa.gov/pub/data/omni/high_res_omni/"
                           "omni_min1999.asc -> /tmp/ves_omni_dry/omni_min1999.asc",
                           "high_res_omni/omni_min2001.asc", "high_res_omni/omni_min2002.asc"}) {
    EXPECT_NE(dry.output.find(line), std::string::npos) << line << " not in: " << dry.output;
  }
  EXPECT_EQ(dry.output.find("omni_min2000"), std::string::npos);
  const ScriptRun help = run(kScript + " --help");
  EXPECT_EQ(help.status, 0);
  EXPECT_NE(help.output.find("Usage"), std::string::npos);
  const ScriptRun bad_year = run(kScript + " --dry-run 19x5");
  EXPECT_NE(bad_year.status, 0);
  EXPECT_NE(bad_year.output.find("'19x5' is not a year"), std::string::npos) << bad_year.output;
  const ScriptRun backwards = run(kScript + " --dry-run 2005-2001");
  EXPECT_NE(backwards.status, 0);
  const ScriptRun unknown = run(kScript + " --frobnicate 2001");
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.output.find("unknown option"), std::string::npos);
  const ScriptRun none = run(kScript + " --dry-run");
  EXPECT_NE(none.status, 0);
}

TEST(DownloadOmniScript, CachesAndVerifiesChecksumsAgainstAFileMirror) {
  if (run("command -v curl && command -v sha256sum").status != 0) {
    GTEST_SKIP() << "curl or sha256sum not installed";
  }
  const auto mirror = temp_dir("mirror"), data = temp_dir("data");
  write_file(mirror / "omni_min1997.asc",
             hro_record(1997, 1, 0, 0, 400, kNaN, kNaN, kNaN, 5) + "\n");
  const std::string env = "VES_OMNI_URL=file://" + mirror.string() + " ";
  const std::string cmd = env + kScript + " --dir " + data.string() + " 1997";
  const ScriptRun first = run(cmd);
  ASSERT_EQ(first.status, 0) << first.output;
  EXPECT_TRUE(std::filesystem::exists(data / "omni_min1997.asc"));
  EXPECT_TRUE(std::filesystem::exists(data / "SHA256SUMS"));
  const ScriptRun second = run(cmd);  // cached: not downloaded again
  EXPECT_EQ(second.status, 0);
  EXPECT_NE(second.output.find("checksum ok"), std::string::npos) << second.output;
  EXPECT_EQ(run(env + kScript + " --verify --dir " + data.string()).status, 0);
  // A corrupted file fails verification and is downloaded again.
  write_file(data / "omni_min1997.asc", "corrupt\n");
  EXPECT_NE(run(env + kScript + " --verify --dir " + data.string()).status, 0);
  const ScriptRun repair = run(cmd);
  EXPECT_EQ(repair.status, 0) << repair.output;
  EXPECT_NE(repair.output.find("checksum differs"), std::string::npos) << repair.output;
  EXPECT_EQ(read_omni_hro_file((data / "omni_min1997.asc").string()).size(), 1u);
  // A year the mirror does not have: a clear error, non-zero exit.
  const ScriptRun missing = run(env + kScript + " --dir " + data.string() + " 1998");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find("could not download"), std::string::npos) << missing.output;
}

TEST(SolarWind, DataFolderLabelHasNoAbsolutePathOfThisMachine) {
  namespace fs = std::filesystem;
  EXPECT_EQ(omni_dir_label("../shared/data/omni/2020"), "../shared/data/omni/2020");  // as given
  EXPECT_EQ(omni_dir_label("data/./omni/"), "data/omni/");
  const fs::path cwd = fs::current_path();
  EXPECT_EQ(omni_dir_label((cwd / "omni" / "2020").string()), "omni/2020");  // inside the cwd
  EXPECT_EQ(omni_dir_label("/tmp/vexp/omni"), ".../omni");                   // elsewhere
  EXPECT_EQ(omni_dir_label("/tmp/vexp/omni/"), ".../omni");
}

}  // namespace
}  // namespace ves
