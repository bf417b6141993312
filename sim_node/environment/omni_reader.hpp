// Readers for NASA OMNIWeb 1-minute solar wind files.
//
// - HRO ASCII (`omni_minYYYY.asc`, NASA SPDF high_res_omni): 46 fixed-width fields a record,
//   Fortran format (2I4,4I3,3I4,2I7,F6.2,I7,8F8.2,4F8.1,F7.2,F9.0,F6.2,2F7.2,F6.1,6F8.2,7I6,F7.2,
//   F5.1) = 299 characters. Used: 1-4 year, day of year, hour, minute; 22 flow speed [km/s];
//   23-25 Vx, Vy, Vz GSE [km/s]; 26 proton density [1/cm^3]. Fill values (all 9s: 99999.9 for
//   speed and velocity, 999.99 for density) become NaN.
// - CSV exports with a header naming the columns; `timestamp` ("YYYY-MM-DD HH:MM[:SS]"),
//   `speed` [km/s] and `proton_density` [1/cm^3] are required, optional `vx_gse`, `vy_gse`,
//   `vz_gse` [km/s]; an empty field is missing.
// Values are converted to SI (1/m^3, m/s). Any malformed line throws OmniFormatError naming the
// file, the 1-based line number and what is wrong.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "environment/solar_wind_series.hpp"

namespace ves {

class OmniFormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads one HRO 1-minute ASCII file. Blank lines are skipped; trailing '\r' is accepted.
std::vector<OmniRecord> read_omni_hro_file(const std::string& path);

// Reads one CSV export (e.g. OMNI_HIGH_RES_1min_YYYYMM.csv).
std::vector<OmniRecord> read_omni_csv_file(const std::string& path);

// Reads a file of either kind, chosen by its extension (.asc/.dat/.txt -> HRO, .csv -> CSV).
std::vector<OmniRecord> read_omni_file(const std::string& path);

// Reads several files into one record list, in the given order (see build_solar_wind_series for
// how duplicates resolve).
std::vector<OmniRecord> read_omni_files(const std::vector<std::string>& paths);

}  // namespace ves
