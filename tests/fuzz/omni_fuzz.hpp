// The body of the two OMNI harnesses (omni_hro_fuzz, omni_csv_fuzz): the bytes are a file of
// the kind `suffix` names, read as sim_node reads it, then merged into a series as realsw=true
// does (sim_node/environment/omni_reader.*, solar_wind_series.*).
// Property: the only error of the reader is OmniFormatError naming the file; the series
// builder refuses only a span of over 200 years (std::invalid_argument).
#pragma once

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
  try {
    if (!records.empty()) (void)build_solar_wind_series(records);
  } catch (const std::invalid_argument&) {
    // Documented refusal: records spanning over 200 years (wrong time stamps).
  }
}

}  // namespace ves::fuzz
