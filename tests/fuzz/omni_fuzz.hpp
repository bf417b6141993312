// The body of the two OMNI harnesses (omni_hro_fuzz, omni_csv_fuzz): the bytes are a file of
// the kind `suffix` names, read as sim_node reads it, then merged into a series as realsw=true
// does (sim_node/environment/omni_reader.*, solar_wind_series.*).
// Property: the only error of the reader is OmniFormatError naming the file.
#pragma once

#include <algorithm>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "environment/omni_reader.hpp"
#include "environment/solar_wind_series.hpp"
#include "fuzz_util.hpp"

namespace ves::fuzz {

inline void fuzz_omni_file(const std::string& suffix, const std::uint8_t* data, std::size_t size) {
  static const std::string path = temp_path("omni" + suffix);
  write_bytes(path, data, size);
  std::vector<OmniRecord> records;
  try {
    records = read_omni_file(path);
  } catch (const OmniFormatError& e) {
    require_mentions(e.what(), path);
    return;
  }
  // The series costs time and memory in proportion to the span of the records (up to the
  // 200-year cap: 1e8 minutes, 1.8 GB); the fuzzer builds it for spans of up to two years, which
  // run every path of the builder.
  if (records.empty()) return;
  auto [first, last] = std::minmax_element(
      records.begin(), records.end(),
      [](const OmniRecord& a, const OmniRecord& b) { return a.unix_minute < b.unix_minute; });
  if (last->unix_minute - first->unix_minute > 2 * 527040) return;
  (void)build_solar_wind_series(records);
}

}  // namespace ves::fuzz
