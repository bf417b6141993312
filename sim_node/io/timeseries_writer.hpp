// Time-series output: one record per sample of named, unit-carrying columns (scalars, or
// fixed-size vectors such as per-tether tensions) appended to a CSV file and/or a netCDF-4 file.
//
// File layout and robustness (docs/output_files.md):
// - CSV `BASE.csv`: one header line `time [s],name [units],vec[0] [units],...`, then one line per
//   record, numbers in the shortest form that reads back exactly (<= 17 digits), "nan" for a
//   value not set.
// - netCDF-4 `BASE.nc`, CF-1.8 style: an unlimited dimension `time` with coordinate variable
//   `time` (units "s"); a vector column of size n gets dimension (time, DIM) where DIM (default
//   "tether") has its own integer coordinate variable 0..n-1; every variable has long_name and
//   units; a value not set is the _FillValue NaN.
// - Both files are written in place under their final names (no temporary name), and flushed
//   (CSV write(2) / nc_sync) every `flush_every` records, so a run that is killed leaves files
//   readable up to the last flushed record (in netCDF, a record being written when the process
//   died may be present with some values at the fill value NaN), and a user can watch the CSV
//   grow. CSV records are buffered by the writer (not stdio) and reach the file only as whole
//   records, each inside one write(2), however long a record is: the file never ends inside a
//   line between calls (a partial last line only if the process dies inside write(2)). A
//   netCDF-4 file that is open for writing is locked by HDF5: read it live with
//   HDF5_USE_FILE_LOCKING=FALSE. An existing file of the same name is replaced when the writer
//   opens.
// - Not thread-safe: one writer is used from one thread (the netCDF library is not thread-safe).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "physics/common/fnv1a.hpp"

namespace ves::io {

enum class OutputFormat { kCsv, kNetcdf, kBoth };

// "csv", "netcdf" or "both" (the output_format option); throws std::invalid_argument otherwise.
OutputFormat parse_output_format(const std::string& text);

struct TimeSeriesColumn {
  std::string name;       // [A-Za-z_][A-Za-z0-9_]*, unique, not "time" nor a dimension name
  std::string units;      // UDUNITS style: "N", "m/s", "1" for dimensionless
  std::string long_name;  // human-readable meaning
  std::size_t count = 0;  // 0: one scalar per record; n >= 1: n values per record along dimension
  std::string dimension = "tether";  // name of the vector dimension (all users agree on size)
};

// Where a run's output stood at a checkpoint: a restored run continues the same files from
// there (TimeSeriesOptions::resume), so that they end up as an uninterrupted run's.
struct TimeSeriesResume {
  std::size_t records = 0;        // records written
  double last_time_s = 0.0;       // time of the last of them [s]
  std::uint64_t csv_bytes = 0;    // CSV bytes written, header included
  std::uint64_t csv_fnv1a64 = 0;  // FNV-1a 64 of those bytes (detects another run's file)
};

struct TimeSeriesOptions {
  std::string base_path;  // files base_path + ".csv" and/or base_path + ".nc"
  OutputFormat format = OutputFormat::kBoth;
  int flush_every = 1;                                          // records between flushes, >= 1
  std::string title;                                            // netCDF global attribute "title"
  std::vector<std::pair<std::string, std::string>> attributes;  // more global text attributes
  // Continue existing files instead of creating them: the CSV is cut back to csv_bytes (its
  // first csv_bytes must hash to csv_fnv1a64), the netCDF file is rewritten with its first
  // `records` records (so whatever a killed run wrote after the checkpoint is gone). Throws
  // std::runtime_error naming the file when it is missing, shorter, or not this run's.
  std::optional<TimeSeriesResume> resume;
};

class TimeSeriesWriter {
 public:
  // Creates the file(s) and writes the header. Throws std::invalid_argument for bad columns or
  // options, std::runtime_error (CSV) or ves::io::NetcdfError when a file cannot be created.
  TimeSeriesWriter(TimeSeriesOptions options, std::vector<TimeSeriesColumn> columns);
  ~TimeSeriesWriter();  // closes; an error here is printed to stderr (never thrown)
  TimeSeriesWriter(const TimeSeriesWriter&) = delete;
  TimeSeriesWriter& operator=(const TimeSeriesWriter&) = delete;

  // Index of a column by name; throws std::invalid_argument naming the nearest misses.
  std::size_t column(const std::string& name) const;

  // Stage values of the next record (scalar column; or all `count` values of a vector column).
  void set(std::size_t column, double value);
  void set(std::size_t column, const double* values, std::size_t count);
  void set(std::size_t column, const std::vector<double>& values) {
    set(column, values.data(), values.size());
  }

  // Appends the staged values as the record at time_s (finite, strictly increasing), then
  // resets every staged value to NaN. Flushes every flush_every records.
  void write_record(double time_s);

  void flush();
  // Flushes and closes the files; further writes throw. Throws on a write/close error.
  void close();

  std::size_t records_written() const { return records_; }
  // Flushes, then returns where the files stand (for a checkpoint).
  TimeSeriesResume resume_point();
  // write(2) calls on the CSV file so far, header included (tests: a record takes one call).
  std::size_t csv_write_calls() const { return csv_write_calls_; }
  const std::vector<TimeSeriesColumn>& columns() const { return columns_; }
  std::string csv_path() const;     // "" if no CSV
  std::string netcdf_path() const;  // "" if no netCDF

 private:
  void open_csv();
  void resume_csv(const TimeSeriesResume& at);
  void open_netcdf(const std::string& path);
  void resume_netcdf(const TimeSeriesResume& at);
  // Hands csv_pending_ (whole records) to the kernel in one write(2) and empties it; throws
  // std::runtime_error naming the file on an error.
  void write_csv_pending();

  TimeSeriesOptions options_;
  std::vector<TimeSeriesColumn> columns_;
  std::vector<std::size_t> offsets_;  // first staged value of each column
  std::vector<double> staged_;        // all values of the next record, flat
  std::vector<int> varids_;           // netCDF variable of each column
  int time_varid_ = -1;
  int ncid_ = -1;
  int csv_fd_ = -1;          // CSV file descriptor, -1: no CSV (or closed)
  std::string csv_line_;     // reused buffer for one CSV record
  std::string csv_pending_;  // whole records not yet written (at most flush_every - 1 or so)
  std::size_t csv_write_calls_ = 0;
  std::uint64_t csv_bytes_ = 0;  // CSV bytes handed to write(2)
  Fnv1a64 csv_hash_;             // FNV-1a 64 of them
  std::size_t records_ = 0;
  double last_time_ = 0.0;
  bool closed_ = false;
};

}  // namespace ves::io
