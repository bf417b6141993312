// Helpers shared by the solar wind tests: shared-data paths and small files written by the tests.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace ves::test {

inline std::string omni_data_dir() {
  return std::string(VES_SHARED_DATA_DIR) + "/omni";
}

inline std::vector<std::string> omni_2020_csv_files(int first_month = 1, int last_month = 12) {
  std::vector<std::string> files;
  for (int month = first_month; month <= last_month; ++month) {
    char name[64];
    std::snprintf(name, sizeof name, "/2020/OMNI_HIGH_RES_1min_2020%02d.csv", month);
    files.push_back(omni_data_dir() + name);
  }
  return files;
}

// GTEST_SKIP()s the calling test (via the macro below) when a shared file is missing.
#define VES_REQUIRE_FILE(path)                                                              \
  do {                                                                                      \
    if (!std::filesystem::exists(path)) {                                                   \
      GTEST_SKIP() << "shared test data missing: " << (path)                                \
                   << " (the real OMNI data lives in ../shared/data/omni, see its README)"; \
    }                                                                                       \
  } while (0)

// A fresh temporary folder for one test.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() /
      ("ves_sw_" + name + "_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
       "_" + std::to_string(static_cast<long>(std::hash<std::string>()(name) % 100000)));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// One OMNI HRO record in the official fixed-width layout; speed/velocity in km/s, density in
// 1/cm^3; pass NAN for a fill value.
inline std::string hro_record(int year, int doy, int hour, int minute, double speed_km_s, double vx,
                              double vy, double vz, double density_cm3) {
  auto f81 = [](double v) {
    char b[16];
    std::snprintf(b, sizeof b, "%8.1f", std::isnan(v) ? 99999.9 : v);
    return std::string(b);
  };
  char head[64];
  std::snprintf(head, sizeof head, "%4d%4d%3d%3d", year, doy, hour, minute);
  std::string line = head;
  line += " 99 99 999 999 999 999999 999999 99.99 999999";                     // fields 5-13
  line += "    4.65   -3.30 9999.99 9999.99    3.20   -0.70 9999.99 9999.99";  // 14-21
  line += f81(speed_km_s) + f81(vx) + f81(vy) + f81(vz);                       // 22-25
  char density[16];
  std::snprintf(density, sizeof density, "%7.2f", std::isnan(density_cm3) ? 999.99 : density_cm3);
  line += density;                                                   // 26
  line += "   24613.  0.91 999.99 999.99 999.9";                     // 27-31
  line += " 9999.99 9999.99 9999.99 9999.99 9999.99 9999.99";        // 32-37
  line += " 99999 99999 99999 99999    -6 99999 99999 999.99 99.9";  // 38-46
  return line;
}

}  // namespace ves::test
