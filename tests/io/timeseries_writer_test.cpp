// Tests of the time-series writer (sim_node/io/timeseries_writer): CSV and netCDF-4 written and
// read back (netCDF with its C API), names, units and CF attributes present, and files that stay
// readable when the writing process dies (never closed, or killed with SIGKILL).
#include "io/timeseries_writer.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "io/netcdf_error.hpp"

using ves::io::OutputFormat;
using ves::io::TimeSeriesColumn;
using ves::io::TimeSeriesOptions;
using ves::io::TimeSeriesWriter;

namespace {

std::string temp_base(const char* tag) {
  return "/tmp/ves_ts_" + std::string(tag) + "_" + std::to_string(getpid());
}

void remove_outputs(const std::string& base) {
  std::remove((base + ".csv").c_str());
  std::remove((base + ".nc").c_str());
}

std::vector<TimeSeriesColumn> sample_columns(std::size_t n_tethers) {
  return {{"delta_v", "m/s", "accumulated delta-v", 0, "tether"},
          {"tension_root", "N", "tension at each tether root", n_tethers, "tether"},
          {"spin_period", "s", "spin period of the rig", 0, "tether"}};
}

// Deterministic values with awkward digits, to check the exact round trip.
double value_of(std::size_t record, std::size_t column, std::size_t index) {
  return std::sin(1.0 + static_cast<double>(record) * 0.37 + static_cast<double>(column) * 1.1 +
                  static_cast<double>(index) * 0.013) *
         std::pow(10.0, static_cast<double>(record % 7) - 3.0);
}

void write_records(TimeSeriesWriter& w, std::size_t n_records, std::size_t n_tethers) {
  std::vector<double> tension(n_tethers);
  for (std::size_t r = 0; r < n_records; ++r) {
    w.set(0, value_of(r, 0, 0));
    for (std::size_t i = 0; i < n_tethers; ++i) tension[i] = value_of(r, 1, i);
    w.set(w.column("tension_root"), tension);
    if (r != 2) w.set(2, value_of(r, 2, 0));  // record 2: spin_period left unset -> NaN
    w.write_record(10.0 * static_cast<double>(r) + 0.1);
  }
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string field;
  while (std::getline(ss, field, ',')) out.push_back(field);
  return out;
}

double parse_double(const std::string& s) {
  double v = 0.0;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), v);
  EXPECT_EQ(res.ptr, s.data() + s.size()) << s;
  return v;
}

// Reads the CSV: header fields, then rows of numbers. A last line without its newline (the
// writer died inside write()) is incomplete and skipped.
void read_csv(const std::string& path, std::vector<std::string>& header,
              std::vector<std::vector<double>>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  ASSERT_NE(f, nullptr) << path;
  std::string text;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, f)) > 0) text.append(buf, n);
  std::fclose(f);
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1) {
    lines.push_back(text.substr(start, nl - start));
  }
  ASSERT_FALSE(lines.empty());
  header = split(lines[0]);
  rows.clear();
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::vector<double> row;
    for (const auto& field : split(lines[i])) row.push_back(parse_double(field));
    rows.push_back(row);
  }
}

std::string text_attribute(int ncid, int varid, const char* name) {
  std::size_t len = 0;
  if (nc_inq_attlen(ncid, varid, name, &len) != NC_NOERR) return "<missing>";
  std::string s(len, '\0');
  EXPECT_EQ(nc_get_att_text(ncid, varid, name, s.data()), NC_NOERR);
  return s;
}

// Checks the netCDF file against what write_records wrote for n_records.
// n_records = kAny: accept the record count found (returned), check every record.
constexpr std::size_t kAny = static_cast<std::size_t>(-1);

// last_may_be_partial: the file of a killed writer may end with one record that HDF5 only
// partly wrote to disk; its values must then each be either right or NaN (the fill value).
void check_netcdf_file(const std::string& path, std::size_t n_records, std::size_t n_tethers,
                       std::size_t* found = nullptr, bool last_may_be_partial = false) {
  int ncid = -1;
  ASSERT_EQ(nc_open(path.c_str(), NC_NOWRITE, &ncid), NC_NOERR) << path;
  int time_dim = -1, tether_dim = -1, unlimited = -1;
  ASSERT_EQ(nc_inq_dimid(ncid, "time", &time_dim), NC_NOERR);
  ASSERT_EQ(nc_inq_dimid(ncid, "tether", &tether_dim), NC_NOERR);
  ASSERT_EQ(nc_inq_unlimdim(ncid, &unlimited), NC_NOERR);
  EXPECT_EQ(unlimited, time_dim);
  std::size_t n_time = 0, n_tether = 0;
  nc_inq_dimlen(ncid, time_dim, &n_time);
  nc_inq_dimlen(ncid, tether_dim, &n_tether);
  if (n_records == kAny) n_records = n_time;
  if (found) *found = n_time;
  EXPECT_EQ(n_time, n_records);
  EXPECT_EQ(n_tether, n_tethers);
  EXPECT_EQ(text_attribute(ncid, NC_GLOBAL, "Conventions"), "CF-1.8");

  int tv = -1, dv = -1, trv = -1, sv = -1, cv = -1;
  ASSERT_EQ(nc_inq_varid(ncid, "time", &tv), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(ncid, "delta_v", &dv), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(ncid, "tension_root", &trv), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(ncid, "spin_period", &sv), NC_NOERR);
  ASSERT_EQ(nc_inq_varid(ncid, "tether", &cv), NC_NOERR);
  EXPECT_EQ(text_attribute(ncid, tv, "units"), "s");
  EXPECT_EQ(text_attribute(ncid, tv, "standard_name"), "time");
  EXPECT_EQ(text_attribute(ncid, dv, "units"), "m/s");
  EXPECT_EQ(text_attribute(ncid, dv, "long_name"), "accumulated delta-v");
  EXPECT_EQ(text_attribute(ncid, trv, "units"), "N");
  EXPECT_EQ(text_attribute(ncid, trv, "long_name"), "tension at each tether root");
  EXPECT_EQ(text_attribute(ncid, sv, "units"), "s");
  EXPECT_NE(text_attribute(ncid, cv, "long_name"), "<missing>");
  int ndims = 0, dims[2] = {-1, -1};
  nc_inq_varndims(ncid, trv, &ndims);
  nc_inq_vardimid(ncid, trv, dims);
  EXPECT_EQ(ndims, 2);
  EXPECT_EQ(dims[0], time_dim);
  EXPECT_EQ(dims[1], tether_dim);

  if (n_records > 0) {
    std::vector<double> time(n_records), delta_v(n_records), spin(n_records),
        tension(n_records * n_tethers);
    ASSERT_EQ(nc_get_var_double(ncid, tv, time.data()), NC_NOERR);
    ASSERT_EQ(nc_get_var_double(ncid, dv, delta_v.data()), NC_NOERR);
    ASSERT_EQ(nc_get_var_double(ncid, sv, spin.data()), NC_NOERR);
    ASSERT_EQ(nc_get_var_double(ncid, trv, tension.data()), NC_NOERR);
    for (std::size_t r = 0; r < n_records; ++r) {
      const bool partial_ok = last_may_be_partial && r + 1 == n_records;
      auto expect_value = [&](double got, double want) {
        if (partial_ok && std::isnan(got)) return;
        EXPECT_EQ(got, want) << "record " << r << " of " << n_records;
      };
      expect_value(time[r], 10.0 * static_cast<double>(r) + 0.1);
      expect_value(delta_v[r], value_of(r, 0, 0));
      if (r == 2) {
        EXPECT_TRUE(std::isnan(spin[r]));
      } else {
        expect_value(spin[r], value_of(r, 2, 0));
      }
      for (std::size_t i = 0; i < n_tethers; ++i) {
        expect_value(tension[r * n_tethers + i], value_of(r, 1, i));
      }
    }
    std::vector<int> index(n_tethers);
    ASSERT_EQ(nc_get_var_int(ncid, cv, index.data()), NC_NOERR);
    for (std::size_t i = 0; i < n_tethers; ++i) EXPECT_EQ(index[i], static_cast<int>(i));
  }
  nc_close(ncid);
}

void check_csv_file(const std::string& path, std::size_t n_records, std::size_t n_tethers,
                    std::size_t* found = nullptr) {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  read_csv(path, header, rows);
  ASSERT_EQ(header.size(), 3 + n_tethers);
  EXPECT_EQ(header[0], "time [s]");
  EXPECT_EQ(header[1], "delta_v [m/s]");
  EXPECT_EQ(header[2], "tension_root[0] [N]");
  EXPECT_EQ(header[1 + n_tethers], "tension_root[" + std::to_string(n_tethers - 1) + "] [N]");
  EXPECT_EQ(header.back(), "spin_period [s]");
  if (n_records == kAny) n_records = rows.size();
  if (found) *found = rows.size();
  ASSERT_EQ(rows.size(), n_records);
  for (std::size_t r = 0; r < n_records; ++r) {
    ASSERT_EQ(rows[r].size(), header.size());
    EXPECT_EQ(rows[r][0], 10.0 * static_cast<double>(r) + 0.1);  // bitwise: shortest round trip
    EXPECT_EQ(rows[r][1], value_of(r, 0, 0));
    for (std::size_t i = 0; i < n_tethers; ++i) EXPECT_EQ(rows[r][2 + i], value_of(r, 1, i));
    if (r == 2) {
      EXPECT_TRUE(std::isnan(rows[r].back()));
    } else {
      EXPECT_EQ(rows[r].back(), value_of(r, 2, 0));
    }
  }
}

}  // namespace

TEST(TimeSeriesWriter, WritesAndReadsBackBothFormats) {
  const std::string base = temp_base("both");
  {
    TimeSeriesWriter w({base, OutputFormat::kBoth, 1, "test run", {{"history", "unit test"}}, {}},
                       sample_columns(5));
    EXPECT_EQ(w.csv_path(), base + ".csv");
    EXPECT_EQ(w.netcdf_path(), base + ".nc");
    write_records(w, 25, 5);
    EXPECT_EQ(w.records_written(), 25u);
    w.close();
  }
  check_csv_file(base + ".csv", 25, 5);
  check_netcdf_file(base + ".nc", 25, 5);
  remove_outputs(base);
}

TEST(TimeSeriesWriter, SingleFormatWritesOnlyThatFile) {
  const std::string base = temp_base("single");
  remove_outputs(base);
  {
    TimeSeriesWriter w({base, OutputFormat::kCsv, 3, "", {}, {}}, sample_columns(2));
    write_records(w, 4, 2);
  }
  EXPECT_EQ(access((base + ".nc").c_str(), F_OK), -1);
  check_csv_file(base + ".csv", 4, 2);
  remove_outputs(base);
  {
    TimeSeriesWriter w({base, OutputFormat::kNetcdf, 1, "", {}, {}}, sample_columns(2));
    write_records(w, 4, 2);
  }
  EXPECT_EQ(access((base + ".csv").c_str(), F_OK), -1);
  check_netcdf_file(base + ".nc", 4, 2);
  remove_outputs(base);
  EXPECT_EQ(ves::io::parse_output_format("netcdf"), OutputFormat::kNetcdf);
  EXPECT_THROW(ves::io::parse_output_format("hdf5"), std::invalid_argument);
}

// The writer is never closed: the child process ends with _exit (no destructors), or is killed
// with SIGKILL in the middle of its run. Everything flushed must be readable.
TEST(TimeSeriesWriter, FilesStayReadableAfterAbruptStop) {
  for (int how = 0; how < 2; ++how) {
    const std::string base = temp_base(how == 0 ? "exit" : "kill");
    const std::size_t n_records = 40;
    const pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      auto* w = new TimeSeriesWriter({base, OutputFormat::kBoth, 1, "", {}, {}}, sample_columns(7));
      write_records(*w, n_records, 7);
      if (how == 1) raise(SIGKILL);
      _exit(0);  // no close, no destructor
    }
    int status = 0;
    ASSERT_EQ(waitpid(pid, &status, 0), pid);
    if (how == 1) {
      ASSERT_TRUE(WIFSIGNALED(status));
      EXPECT_EQ(WTERMSIG(status), SIGKILL);
    } else {
      ASSERT_TRUE(WIFEXITED(status));
    }
    check_csv_file(base + ".csv", n_records, 7);
    check_netcdf_file(base + ".nc", n_records, 7);
    remove_outputs(base);
  }
}

// A child writes records as fast as it can; the parent kills it with SIGKILL at an arbitrary
// moment of the run (once the CSV holds at least 30 lines). Both files hold a consistent prefix.
TEST(TimeSeriesWriter, KilledMidRunLeavesReadablePrefix) {
  const std::string base = temp_base("midrun");
  remove_outputs(base);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    TimeSeriesWriter w({base, OutputFormat::kBoth, 1, "", {}, {}}, sample_columns(7));
    write_records(w, 1000000, 7);
    _exit(3);  // not reached in practice: the parent kills the child long before
  }
  // Poll the CSV (no timing assumptions beyond "the child makes progress").
  for (int i = 0; i < 20000; ++i) {
    std::ifstream in(base + ".csv");
    std::size_t lines = 0;
    std::string line;
    while (std::getline(in, line)) ++lines;
    if (lines > 30) break;
    usleep(1000);
  }
  ASSERT_EQ(kill(pid, SIGKILL), 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the child finished before it was killed";
  std::size_t csv_records = 0, nc_records = 0;
  check_csv_file(base + ".csv", kAny, 7, &csv_records);
  check_netcdf_file(base + ".nc", kAny, 7, &nc_records, /*last_may_be_partial=*/true);
  EXPECT_GE(csv_records, 30u);
  // Each file is flushed after every record: they differ by at most the record in progress.
  EXPECT_LE(csv_records > nc_records ? csv_records - nc_records : nc_records - csv_records, 1u);
  remove_outputs(base);
}

// Reads a whole file as text.
std::string file_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A record of 100 columns x 70 values (~130 kB, far beyond stdio's 4 KiB buffer) reaches the CSV
// whole, in one write(2): after every write_record the file ends with a newline and holds as
// many records as write calls were made (header apart), and the flush writes the rest.
TEST(TimeSeriesWriter, LongRecordsReachTheCsvWholeInOneWrite) {
  const std::string base = temp_base("long");
  remove_outputs(base);
  constexpr std::size_t kColumns = 100, kValues = 70, kRecords = 7;
  std::vector<TimeSeriesColumn> columns;
  for (std::size_t c = 0; c < kColumns; ++c) {
    columns.push_back({"v" + std::to_string(c), "N", "a vector column", kValues, "tether"});
  }
  TimeSeriesWriter w({base, OutputFormat::kCsv, 3, "", {}, {}}, columns);
  EXPECT_EQ(w.csv_write_calls(), 1u);  // the header
  const std::size_t header_bytes = file_text(base + ".csv").size();
  std::vector<double> values(kValues);
  std::size_t record_bytes = 0;
  for (std::size_t r = 0; r < kRecords; ++r) {
    for (std::size_t c = 0; c < kColumns; ++c) {
      for (std::size_t i = 0; i < kValues; ++i) values[i] = value_of(r, c, i);
      w.set(c, values);
    }
    w.write_record(static_cast<double>(r) + 0.5);
    const std::string text = file_text(base + ".csv");
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << "record " << r << ": the file ends inside a line";
    const auto lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    EXPECT_EQ(lines - 1, w.csv_write_calls() - 1) << "record " << r << ": not one write each";
    // The second record does not fit the buffer with the first: the first goes out alone.
    if (r == 1) record_bytes = text.size() - header_bytes;
  }
  EXPECT_GT(record_bytes, 100000u);
  w.flush();
  EXPECT_EQ(w.csv_write_calls(), 1 + kRecords);
  w.close();
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  read_csv(base + ".csv", header, rows);
  ASSERT_EQ(header.size(), 1 + kColumns * kValues);
  ASSERT_EQ(rows.size(), kRecords);
  for (std::size_t r = 0; r < kRecords; ++r) {
    ASSERT_EQ(rows[r].size(), header.size());
    EXPECT_EQ(rows[r][1 + 37 * kValues + 11], value_of(r, 37, 11));
    EXPECT_EQ(rows[r].back(), value_of(r, kColumns - 1, kValues - 1));
  }
  remove_outputs(base);
}

// flush_every keeps its meaning: short records wait in the writer until the flush is due, then
// all of them go out in one write(2); nothing of them is in the file before.
TEST(TimeSeriesWriter, ShortRecordsWaitForTheFlush) {
  const std::string base = temp_base("flush_every");
  remove_outputs(base);
  TimeSeriesWriter w({base, OutputFormat::kCsv, 3, "", {}, {}}, sample_columns(2));
  const std::string header = file_text(base + ".csv");
  EXPECT_EQ(header.back(), '\n');
  write_records(w, 2, 2);
  EXPECT_EQ(file_text(base + ".csv"), header);
  EXPECT_EQ(w.csv_write_calls(), 1u);
  w.set(0, value_of(2, 0, 0));
  w.write_record(20.1);  // the third record: the flush is due
  EXPECT_EQ(w.csv_write_calls(), 2u);
  const std::string text = file_text(base + ".csv");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 4);
  EXPECT_EQ(text.back(), '\n');
  w.set(0, 1.0);
  w.write_record(30.1);
  w.close();  // closing writes the rest
  EXPECT_EQ(w.csv_write_calls(), 3u);
  const std::string closed = file_text(base + ".csv");
  EXPECT_EQ(std::count(closed.begin(), closed.end(), '\n'), 5);
  remove_outputs(base);
}

TEST(TimeSeriesWriter, BadColumnsAndRecordsAreClearErrors) {
  const std::string base = temp_base("bad");
  auto make = [&](std::vector<TimeSeriesColumn> cols) {
    TimeSeriesWriter w({base, OutputFormat::kCsv, 1, "", {}, {}}, std::move(cols));
  };
  EXPECT_THROW(make({{"time", "s", "", 0, "tether"}}), std::invalid_argument);
  EXPECT_THROW(make({{"a", "N", "", 0, "tether"}, {"a", "N", "", 0, "tether"}}),
               std::invalid_argument);
  EXPECT_THROW(make({{"2x", "N", "", 0, "tether"}}), std::invalid_argument);
  EXPECT_THROW(make({{"x", "", "", 0, "tether"}}), std::invalid_argument);  // units required
  EXPECT_THROW(make({{"x", "N,m", "", 0, "tether"}}), std::invalid_argument);
  EXPECT_THROW(make({{"a", "N", "", 3, "tether"}, {"b", "N", "", 4, "tether"}}),
               std::invalid_argument);
  try {
    make({{"a", "N", "", 3, "tether"}, {"b", "N", "", 4, "tether"}});
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("'b' has 4 values along 'tether'"), std::string::npos)
        << e.what();
  }
  TimeSeriesWriter w({base, OutputFormat::kBoth, 1, "", {}, {}}, sample_columns(3));
  EXPECT_THROW(w.column("tension_tip"), std::invalid_argument);
  EXPECT_THROW(w.set(1, 1.0), std::invalid_argument);  // vector column given one value
  EXPECT_THROW(w.set(1, std::vector<double>{1.0, 2.0}), std::invalid_argument);
  EXPECT_THROW(w.set(9, 1.0), std::invalid_argument);
  w.write_record(1.0);
  EXPECT_THROW(w.write_record(1.0), std::invalid_argument);  // time must increase
  EXPECT_THROW(w.write_record(std::nan("")), std::invalid_argument);
  w.close();
  EXPECT_THROW(w.write_record(2.0), std::logic_error);
  remove_outputs(base);
}

TEST(TimeSeriesWriter, NetcdfErrorNamesFileAndMessage) {
  const std::string base = "/nonexistent_dir_ves/out";
  try {
    TimeSeriesWriter w({base, OutputFormat::kNetcdf, 1, "", {}, {}}, sample_columns(1));
    FAIL() << "no error";
  } catch (const ves::io::NetcdfError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("/nonexistent_dir_ves/out.nc"), std::string::npos) << msg;
    EXPECT_NE(msg.find(nc_strerror(e.status())), std::string::npos) << msg;
  }
  try {
    TimeSeriesWriter w({base, OutputFormat::kCsv, 1, "", {}, {}}, sample_columns(1));
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_ves/out.csv"), std::string::npos);
  }
}
