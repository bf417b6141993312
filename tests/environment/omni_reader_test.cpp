// OMNI readers: the HRO ASCII and CSV formats on the real January 2020 data (shared, see
// ../shared/data/omni/README.md), cross-checked against each other, and malformed or unusual
// files the test writes itself. Reference counts (records, missing minutes, gap runs) were
// computed independently with awk on the same files (columns 124-131 speed, 156-162 density).
#include <gtest/gtest.h>

#include <cmath>

#include "environment/omni_reader.hpp"
#include "environment/solar_wind_epoch.hpp"
#include "omni_test_util.hpp"

namespace ves {
namespace {

using test::hro_record;
using test::omni_data_dir;
using test::temp_dir;
using test::write_file;

std::size_t count_missing(const std::vector<float>& x) {
  std::size_t n = 0;
  for (float v : x) n += std::isnan(v) ? 1 : 0;
  return n;
}

std::size_t count_gap_runs(const std::vector<float>& x) {
  std::size_t runs = 0;
  bool previous_missing = false;
  for (float v : x) {
    const bool missing = std::isnan(v);
    if (missing && !previous_missing) ++runs;
    previous_missing = missing;
  }
  return runs;
}

TEST(OmniReader, HroJanuary2020CountsAndGaps) {
  const std::string path = omni_data_dir() + "/hro/omni_min202001.asc";
  VES_REQUIRE_FILE(path);
  const std::vector<OmniRecord> records = read_omni_hro_file(path);
  ASSERT_EQ(records.size(), 44640u);  // 31 days x 1440 minutes
  EXPECT_EQ(records.front().unix_minute, days_from_civil(2020, 1, 1) * 1440);
  EXPECT_EQ(records.back().unix_minute, days_from_civil(2020, 1, 31) * 1440 + 23 * 60 + 59);
  // The first record: 295.3 km/s, 5.22 /cm^3, no velocity vector (fill values).
  EXPECT_DOUBLE_EQ(records[0].speed_m_s, 295.3e3);
  EXPECT_DOUBLE_EQ(records[0].density_m3, 5.22e6);
  EXPECT_TRUE(std::isnan(records[0].vx_gse_m_s));
  // Record 99 (01:38) has |B| but no plasma: fill values are gaps, never numbers.
  EXPECT_TRUE(std::isnan(records[98].speed_m_s));
  EXPECT_TRUE(std::isnan(records[98].density_m3));

  const SolarWindSeries series = build_solar_wind_series(records);
  ASSERT_EQ(series.size(), 44640u);
  EXPECT_EQ(count_missing(series.speed_m_s), 12087u);
  EXPECT_EQ(count_missing(series.density_m3), 12087u);
  EXPECT_EQ(count_gap_runs(series.speed_m_s), 3683u);
  EXPECT_EQ(count_gap_runs(series.density_m3), 3683u);
  // Speed without a vector: radial flow.
  EXPECT_EQ(series.dir_y[0], 0.0f);
  EXPECT_EQ(series.dir_z[0], 0.0f);
  EXPECT_DOUBLE_EQ(series.velocity_m_s(0).x(), static_cast<double>(series.speed_m_s[0]));
}

TEST(OmniReader, HroAndCsvAgreeMinuteByMinute) {
  const std::string hro_path = omni_data_dir() + "/hro/omni_min202001.asc";
  const std::string csv_path = test::omni_2020_csv_files(1, 1)[0];
  VES_REQUIRE_FILE(hro_path);
  VES_REQUIRE_FILE(csv_path);
  const SolarWindSeries hro = build_solar_wind_series(read_omni_hro_file(hro_path));
  const SolarWindSeries csv = build_solar_wind_series(read_omni_csv_file(csv_path));
  ASSERT_EQ(hro.size(), csv.size());
  ASSERT_EQ(hro.start_minute, csv.start_minute);
  std::size_t compared = 0;
  for (std::size_t i = 0; i < hro.size(); ++i) {
    ASSERT_EQ(std::isnan(hro.speed_m_s[i]), std::isnan(csv.speed_m_s[i])) << "minute " << i;
    ASSERT_EQ(std::isnan(hro.density_m3[i]), std::isnan(csv.density_m3[i])) << "minute " << i;
    if (!std::isnan(hro.speed_m_s[i])) {
      ASSERT_EQ(hro.speed_m_s[i], csv.speed_m_s[i]) << "minute " << i;
      ++compared;
    }
    if (!std::isnan(hro.density_m3[i])) {
      ASSERT_EQ(hro.density_m3[i], csv.density_m3[i]);
    }
  }
  EXPECT_EQ(compared, 44640u - 12087u);
  // Spot values read off the CSV text: 2020-01-15 12:00 missing, 12:05 333.9 km/s 8.4 /cm^3.
  const std::size_t noon15 = static_cast<std::size_t>(14 * 1440 + 12 * 60);
  EXPECT_TRUE(std::isnan(hro.speed_m_s[noon15]));
  EXPECT_EQ(hro.speed_m_s[noon15 + 5], 333.9e3f);
  EXPECT_EQ(hro.density_m3[noon15 + 5], 8.4e6f);
}

TEST(OmniReader, CsvWholeYear2020) {
  const std::vector<std::string> files = test::omni_2020_csv_files();
  for (const auto& f : files) VES_REQUIRE_FILE(f);
  const SolarWindSeries series = build_solar_wind_series(read_omni_files(files));
  EXPECT_EQ(series.size(), 527040u);  // leap year: 366 x 1440
  EXPECT_EQ(series.start_minute, days_from_civil(2020, 1, 1) * 1440);
  EXPECT_EQ(count_missing(series.speed_m_s), 122731u);
  EXPECT_EQ(count_missing(series.density_m3), 122731u);
  EXPECT_EQ(count_gap_runs(series.speed_m_s), 41393u);  // runs across month boundaries count once
  std::size_t beyond = 0;
  for (auto flag : series.flags) beyond += (flag & kBeyondData) ? 1 : 0;
  EXPECT_EQ(beyond, 0u);  // the twelve files cover the year without holes
  // Last minute: 2020-12-31 23:59, 358.5 km/s, 4.23 /cm^3.
  EXPECT_EQ(series.speed_m_s.back(), 358.5e3f);
  EXPECT_EQ(series.density_m3.back(), 4.23e6f);
}

TEST(OmniReader, VectorIsConvertedFromGseToSunSpacecraftFrame) {
  const auto dir = temp_dir("vector");
  const auto path = dir / "omni_min2001.asc";
  write_file(path, hro_record(2001, 32, 5, 7, 450.0, -440.0, 30.0, -80.0, 6.5) + "\n");
  const std::vector<OmniRecord> records = read_omni_hro_file(path.string());
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].unix_minute, days_from_civil(2001, 2, 1) * 1440 + 5 * 60 + 7);
  const SolarWindSeries series = build_solar_wind_series(records);
  const Vec3 v = series.velocity_m_s(0);
  // v = (-Vx, -Vy, Vz)_GSE, scaled to the flow speed (field 22).
  const double norm = std::sqrt(440.0 * 440.0 + 30.0 * 30.0 + 80.0 * 80.0);
  EXPECT_NEAR(v.x(), 450e3 * 440.0 / norm, 0.05);
  EXPECT_NEAR(v.y(), 450e3 * -30.0 / norm, 0.05);
  EXPECT_NEAR(v.z(), 450e3 * -80.0 / norm, 0.05);
  EXPECT_NEAR(v.norm(), 450e3, 0.05);
}

// A small file reserves room for its own records, not a year of them (each read of a one-line
// file allocated 25 MB before; found by tests/fuzz/omni_hro_fuzz, where it capped the fuzzer at
// ~10 inputs/s). A file's last line without a newline is still read.
TEST(OmniReader, SmallFilesReserveForTheirOwnSize) {
  const auto dir = temp_dir("small");
  const auto hro = dir / "omni_min2001.asc";
  write_file(hro, hro_record(2001, 32, 5, 7, 450.0, -440.0, 30.0, -80.0, 6.5) + "\n" +
                      hro_record(2001, 32, 5, 8, 451.0, -441.0, 30.0, -80.0, 6.5));
  const std::vector<OmniRecord> hro_records = read_omni_hro_file(hro.string());
  ASSERT_EQ(hro_records.size(), 2u);
  EXPECT_EQ(hro_records[1].speed_m_s, 451e3);
  EXPECT_LE(hro_records.capacity(), 3u);  // file size / 299 characters a record, + 1
  const auto csv = dir / "omni.csv";
  write_file(csv,
             "timestamp,speed,proton_density\n2001-02-01 05:07,450,6.5\n2001-02-01 05:08,451,6.5");
  const std::vector<OmniRecord> csv_records = read_omni_csv_file(csv.string());
  ASSERT_EQ(csv_records.size(), 2u);
  EXPECT_EQ(csv_records[1].speed_m_s, 451e3);
  EXPECT_LE(csv_records.capacity(), 5u);  // file size / 20 characters a record, + 1
}

TEST(OmniReader, SeveralFilesMergeSortedWithOverlapsAndHoles) {
  const auto dir = temp_dir("merge");
  // File a: day 1, minutes 0-2; file b: minute 2 again (real density, fill speed) and 3;
  // file c (listed first, later in time): minutes 10-11. Minutes 4-9 are in no file.
  write_file(dir / "c.asc", hro_record(2003, 1, 0, 10, 500, NAN, NAN, NAN, 3.0) + "\n" +
                                hro_record(2003, 1, 0, 11, 510, NAN, NAN, NAN, 3.1) + "\n");
  write_file(dir / "a.asc", hro_record(2003, 1, 0, 0, 400, NAN, NAN, NAN, 5.0) + "\n" +
                                hro_record(2003, 1, 0, 1, 401, NAN, NAN, NAN, 5.1) + "\n" +
                                hro_record(2003, 1, 0, 2, 402, NAN, NAN, NAN, NAN) + "\n");
  write_file(dir / "b.asc", hro_record(2003, 1, 0, 2, NAN, NAN, NAN, NAN, 5.2) + "\r\n" +
                                hro_record(2003, 1, 0, 3, 403, NAN, NAN, NAN, 5.3) + "\r\n\n");
  const SolarWindSeries series = build_solar_wind_series(read_omni_files(
      {(dir / "c.asc").string(), (dir / "a.asc").string(), (dir / "b.asc").string()}));
  ASSERT_EQ(series.size(), 12u);
  EXPECT_EQ(series.start_minute, days_from_civil(2003, 1, 1) * 1440);
  EXPECT_EQ(series.speed_m_s[2], 402e3f);   // real speed of a kept against b's fill
  EXPECT_EQ(series.density_m3[2], 5.2e6f);  // real density of b beats a's fill
  EXPECT_EQ(series.speed_m_s[3], 403e3f);
  for (int i = 4; i < 10; ++i) {
    EXPECT_TRUE(std::isnan(series.speed_m_s[i]));
    EXPECT_TRUE(series.flags[i] & kBeyondData);
  }
  EXPECT_EQ(series.flags[3], 0);
  EXPECT_EQ(series.speed_m_s[11], 510e3f);

  // Duplicates with two real values: the later record in the list wins.
  write_file(dir / "d.asc", hro_record(2003, 1, 0, 0, 999.0, NAN, NAN, NAN, 9.0) + "\n");
  const SolarWindSeries again = build_solar_wind_series(
      read_omni_files({(dir / "a.asc").string(), (dir / "d.asc").string()}));
  EXPECT_EQ(again.speed_m_s[0], 999e3f);
  EXPECT_EQ(again.density_m3[0], 9e6f);
}

// Expects read_omni_file(path) to throw OmniFormatError whose message holds every fragment.
void expect_format_error(const std::filesystem::path& path, std::vector<std::string> fragments) {
  try {
    read_omni_file(path.string());
    ADD_FAILURE() << "no error for " << path;
  } catch (const OmniFormatError& error) {
    const std::string message = error.what();
    fragments.push_back(path.string());
    for (const auto& fragment : fragments) {
      EXPECT_NE(message.find(fragment), std::string::npos)
          << "'" << fragment << "' not in: " << message;
    }
  }
}

TEST(OmniReader, MalformedHroLinesNameFileLineAndProblem) {
  const auto dir = temp_dir("bad_hro");
  const std::string good = hro_record(2004, 10, 1, 2, 400, NAN, NAN, NAN, 5.0);

  write_file(dir / "short.asc", good + "\n" + good + "\n" + good.substr(0, 250) + "\n");
  expect_format_error(dir / "short.asc", {":3:", "299 characters", "250"});

  std::string letter = good;
  letter[125] = 'x';
  write_file(dir / "letter.asc", good + "\n" + letter + "\n");
  expect_format_error(dir / "letter.asc", {":2:", "'x'", "column 126"});

  std::string bad_number = good;
  bad_number.replace(155, 7, "  5.2.2");  // density field 26
  write_file(dir / "number.asc", bad_number + "\n");
  expect_format_error(dir / "number.asc", {":1:", "field 26", "proton density", "5.2.2"});

  write_file(dir / "doy.asc",
             good + "\n" + hro_record(2003, 366, 0, 0, 400, NAN, NAN, NAN, 5) + "\n");
  expect_format_error(dir / "doy.asc", {":2:", "day of year 366", "2003"});

  write_file(dir / "minute.asc", hro_record(2004, 1, 0, 61, 400, NAN, NAN, NAN, 5) + "\n");
  expect_format_error(dir / "minute.asc", {":1:", "minute 61"});

  EXPECT_THROW(read_omni_file((dir / "absent.asc").string()), std::runtime_error);
  EXPECT_THROW(read_omni_file((dir / "x.nc").string()), std::invalid_argument);
}

TEST(OmniReader, MalformedCsvLinesNameFileLineAndProblem) {
  const auto dir = temp_dir("bad_csv");
  const std::string header = "timestamp,bavg,speed,proton_density\n";
  write_file(dir / "fields.csv",
             header + "2020-01-01 00:00:00,4.6,300.1,5.0\n2020-01-01 00:01:00,4.6,300.1\n");
  expect_format_error(dir / "fields.csv", {":3:", "expected 4", "got 3"});

  write_file(dir / "time.csv", header + "2020-02-30 00:00:00,4.6,300.1,5.0\n");
  expect_format_error(dir / "time.csv", {":2:", "2020-02-30"});

  write_file(dir / "seconds.csv", header + "2020-01-01 00:00:30,4.6,300.1,5.0\n");
  expect_format_error(dir / "seconds.csv", {":2:", "whole minute"});

  write_file(dir / "text.csv", header + "2020-01-01 00:00:00,4.6,fast,5.0\n");
  expect_format_error(dir / "text.csv", {":2:", "speed", "'fast'"});

  write_file(dir / "header.csv", "time,v,n\n2020-01-01 00:00:00,300,5\n");
  expect_format_error(dir / "header.csv", {":1:", "timestamp, speed and proton_density"});

  write_file(dir / "empty.csv", "");
  expect_format_error(dir / "empty.csv", {"empty file"});

  // Empty fields and fill values are gaps.
  write_file(dir / "ok.csv",
             header + "2020-01-01 00:00:00,4.6,,5.0\n2020-01-01 00:01,4.6,99999.9,999.99\n");
  const auto records = read_omni_csv_file((dir / "ok.csv").string());
  ASSERT_EQ(records.size(), 2u);
  EXPECT_TRUE(std::isnan(records[0].speed_m_s));
  EXPECT_DOUBLE_EQ(records[0].density_m3, 5.0e6);
  EXPECT_TRUE(std::isnan(records[1].speed_m_s));
  EXPECT_TRUE(std::isnan(records[1].density_m3));
}

TEST(SolarWindEpoch, CalendarRoundTrip) {
  EXPECT_EQ(days_from_civil(1970, 1, 1), 0);
  EXPECT_EQ(days_from_civil(2000, 1, 1), 10957);  // 946684800 s / 86400
  EXPECT_EQ(solar_wind_start_minute(20000101, 0), 10957 * 1440);
  EXPECT_EQ(solar_wind_start_minute(20200229, 2359), days_from_civil(2020, 2, 29) * 1440 + 1439);
  EXPECT_EQ(unix_minute_from_doy(2020, 60, 0, 0), days_from_civil(2020, 2, 29) * 1440);
  for (std::int64_t minute :
       {std::int64_t{0}, std::int64_t{26297279}, std::int64_t{15778080 + 527039}}) {
    const UtcMinute utc = utc_from_unix_minute(minute);
    EXPECT_EQ(unix_minute_from_doy(utc.year, utc.day_of_year, utc.hour, utc.minute), minute);
    EXPECT_EQ(days_from_civil(utc.year, static_cast<unsigned>(utc.month),
                              static_cast<unsigned>(utc.day)) *
                      1440 +
                  utc.hour * 60 + utc.minute,
              minute);
  }
  EXPECT_EQ(format_unix_minute(solar_wind_start_minute(19950704, 1230)), "1995-07-04 12:30");
  EXPECT_THROW(solar_wind_start_minute(20010229, 0), std::invalid_argument);
  EXPECT_THROW(solar_wind_start_minute(20001301, 0), std::invalid_argument);
  EXPECT_THROW(solar_wind_start_minute(20000101, 2400), std::invalid_argument);
  EXPECT_THROW(solar_wind_start_minute(20000101, 1260), std::invalid_argument);
}

}  // namespace
}  // namespace ves
