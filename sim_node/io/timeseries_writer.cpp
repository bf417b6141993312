// See timeseries_writer.hpp and docs/output_files.md.
#include "io/timeseries_writer.hpp"

#include <fcntl.h>
#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include "io/netcdf_error.hpp"
#include "physics/common/fnv1a.hpp"
#include "physics/common/number_text.hpp"

namespace ves::io {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Buffered CSV records are written out before a record that would take them beyond this size,
// so that memory stays bounded for a large flush_every (stdio's buffer did the same, but it
// split records; this buffer only ever holds whole records).
constexpr std::size_t kCsvBufferBytes = std::size_t{1} << 16;

bool is_identifier(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

// Units and long names go into one CSV header field: no separators, quotes or line breaks.
bool is_csv_safe(const std::string& s) {
  return s.find_first_of(",\"\n\r") == std::string::npos;
}

void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  out += exact_number_text(v);  // shortest text that reads back to the same double
}

void put_text_attribute(int ncid, int varid, const char* name, const std::string& value,
                        const std::string& path) {
  check_netcdf(nc_put_att_text(ncid, varid, name, value.size(), value.c_str()),
               std::string("nc_put_att_text(") + name + ")", path);
}

}  // namespace

OutputFormat parse_output_format(const std::string& text) {
  if (text == "csv") return OutputFormat::kCsv;
  if (text == "netcdf") return OutputFormat::kNetcdf;
  if (text == "both") return OutputFormat::kBoth;
  throw std::invalid_argument("parse_output_format: '" + text +
                              "' is not an output format (csv, netcdf or both)");
}

TimeSeriesWriter::TimeSeriesWriter(TimeSeriesOptions options, std::vector<TimeSeriesColumn> columns)
    : options_(std::move(options)), columns_(std::move(columns)) {
  const std::string who = "TimeSeriesWriter(" + options_.base_path + "): ";
  if (options_.base_path.empty()) throw std::invalid_argument(who + "empty base path");
  if (options_.flush_every < 1) {
    throw std::invalid_argument(who + "flush_every = " + std::to_string(options_.flush_every) +
                                " must be >= 1");
  }
  // Validate names, units and dimension sizes.
  std::set<std::string> names = {"time"};
  std::map<std::string, std::size_t> dims;
  for (const auto& c : columns_) {
    if (!is_identifier(c.name)) {
      throw std::invalid_argument(who + "column name '" + c.name +
                                  "' must be letters, digits and '_' (not starting with a digit)");
    }
    if (!names.insert(c.name).second) {
      throw std::invalid_argument(who + "column name '" + c.name +
                                  "' is used twice (or is 'time')");
    }
    if (c.units.empty() || !is_csv_safe(c.units) || !is_csv_safe(c.long_name)) {
      throw std::invalid_argument(who + "column '" + c.name + "': units '" + c.units +
                                  "' must be non-empty (\"1\" if dimensionless), and units and "
                                  "long_name must not contain ',', '\"' or line breaks");
    }
    if (c.count > 0) {
      if (!is_identifier(c.dimension) || c.dimension == "time") {
        throw std::invalid_argument(who + "column '" + c.name + "': dimension name '" +
                                    c.dimension + "' is not a valid name");
      }
      const auto it = dims.emplace(c.dimension, c.count).first;
      if (it->second != c.count) {
        throw std::invalid_argument(who + "column '" + c.name + "' has " + std::to_string(c.count) +
                                    " values along '" + c.dimension + "', another column has " +
                                    std::to_string(it->second));
      }
    }
  }
  for (const auto& d : dims) {
    if (names.count(d.first)) {
      throw std::invalid_argument(who + "dimension '" + d.first + "' clashes with a column name");
    }
  }
  std::size_t n = 0;
  for (const auto& c : columns_) {
    offsets_.push_back(n);
    n += c.count == 0 ? 1 : c.count;
  }
  staged_.assign(n, kNaN);
  if (options_.format != OutputFormat::kNetcdf) {
    if (options_.resume)
      resume_csv(*options_.resume);
    else
      open_csv();
  }
  try {
    if (options_.format != OutputFormat::kCsv) {
      if (options_.resume)
        resume_netcdf(*options_.resume);
      else
        open_netcdf(netcdf_path());
    }
  } catch (...) {
    if (csv_fd_ >= 0) ::close(csv_fd_);
    csv_fd_ = -1;
    throw;
  }
}

TimeSeriesWriter::~TimeSeriesWriter() {
  try {
    close();
  } catch (const std::exception& e) {
    std::cerr << "vesvision: closing time series " << options_.base_path << ": " << e.what()
              << "\n";
  }
}

std::string TimeSeriesWriter::csv_path() const {
  return options_.format == OutputFormat::kNetcdf ? std::string() : options_.base_path + ".csv";
}

std::string TimeSeriesWriter::netcdf_path() const {
  return options_.format == OutputFormat::kCsv ? std::string() : options_.base_path + ".nc";
}

void TimeSeriesWriter::open_csv() {
  const std::string path = csv_path();
  csv_fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (csv_fd_ < 0) {
    throw std::runtime_error("TimeSeriesWriter: cannot create '" + path +
                             "': " + std::strerror(errno));
  }
  std::string header = "time [s]";
  for (const auto& c : columns_) {
    if (c.count == 0) {
      header += "," + c.name + " [" + c.units + "]";
    } else {
      for (std::size_t i = 0; i < c.count; ++i) {
        header += "," + c.name + "[" + std::to_string(i) + "] [" + c.units + "]";
      }
    }
  }
  header += "\n";
  csv_pending_ = std::move(header);
  try {
    write_csv_pending();
  } catch (...) {
    ::close(csv_fd_);
    csv_fd_ = -1;
    throw;
  }
}

void TimeSeriesWriter::resume_csv(const TimeSeriesResume& at) {
  const std::string path = csv_path();
  csv_fd_ = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (csv_fd_ < 0)
    throw std::runtime_error("TimeSeriesWriter: cannot continue '" + path +
                             "' from the checkpoint: " + std::strerror(errno));
  // The first csv_bytes must be this run's: hash them as they are read back.
  Fnv1a64 h;
  std::uint64_t left = at.csv_bytes;
  char buf[1 << 16];
  while (left > 0) {
    const ssize_t n = ::read(csv_fd_, buf, std::min<std::uint64_t>(left, sizeof buf));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    h.add_bytes(buf, static_cast<std::size_t>(n));
    left -= static_cast<std::uint64_t>(n);
  }
  const auto fail = [&](const std::string& why) {
    ::close(csv_fd_);
    csv_fd_ = -1;
    throw std::runtime_error("TimeSeriesWriter: cannot continue '" + path +
                             "' from the checkpoint: " + why);
  };
  if (left > 0)
    fail("it holds " + std::to_string(at.csv_bytes - left) + " bytes, the checkpoint expects " +
         std::to_string(at.csv_bytes) + " (a shorter or another file)");
  if (h.value() != at.csv_fnv1a64) fail("its first bytes are not the checkpointed run's output");
  if (::ftruncate(csv_fd_, static_cast<off_t>(at.csv_bytes)) != 0 ||
      ::lseek(csv_fd_, 0, SEEK_END) < 0)
    fail(std::strerror(errno));
  csv_bytes_ = at.csv_bytes;
  csv_hash_ = h;
  records_ = at.records;
  last_time_ = at.last_time_s;
}

TimeSeriesResume TimeSeriesWriter::resume_point() {
  flush();
  TimeSeriesResume r;
  r.records = records_;
  r.last_time_s = last_time_;
  r.csv_bytes = csv_bytes_;
  r.csv_fnv1a64 = csv_hash_.value();
  return r;
}

void TimeSeriesWriter::write_csv_pending() {
  const char* p = csv_pending_.data();
  std::size_t left = csv_pending_.size();
  csv_hash_.add_bytes(p, left);
  csv_bytes_ += left;
  // One write(2) normally takes it all (a regular file); the loop only covers a short write
  // (disk full, or a signal) and EINTR.
  while (left > 0) {
    ++csv_write_calls_;
    const ssize_t n = ::write(csv_fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string reason = n < 0 ? std::strerror(errno) : "nothing written";
      csv_pending_.clear();
      throw std::runtime_error("TimeSeriesWriter: writing '" + csv_path() + "': " + reason);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  csv_pending_.clear();
}

void TimeSeriesWriter::resume_netcdf(const TimeSeriesResume& at) {
  // A killed run's netCDF file may hold records after the checkpoint (or a half-written one):
  // a new file gets the header and the first `records` records, then replaces the old one.
  const std::string path = netcdf_path();
  const std::string part = path + ".resume";
  int old_id = -1;
  check_netcdf(nc_open(path.c_str(), NC_NOWRITE, &old_id), "nc_open (continuing the output)", path);
  try {
    std::size_t stored = 0;
    int time_dim = -1, old_time = -1;
    check_netcdf(nc_inq_dimid(old_id, "time", &time_dim), "nc_inq_dimid(time)", path);
    check_netcdf(nc_inq_dimlen(old_id, time_dim, &stored), "nc_inq_dimlen(time)", path);
    if (stored < at.records)
      throw std::runtime_error("TimeSeriesWriter: cannot continue '" + path + "': it holds " +
                               std::to_string(stored) + " records, the checkpoint expects " +
                               std::to_string(at.records));
    check_netcdf(nc_inq_varid(old_id, "time", &old_time), "nc_inq_varid(time)", path);
    open_netcdf(part);
    std::vector<double> buf;
    std::vector<double> times(at.records);
    const std::size_t first = 0, n_records = at.records;
    if (n_records > 0) {
      check_netcdf(nc_get_vara_double(old_id, old_time, &first, &n_records, times.data()),
                   "nc_get_vara(time)", path);
      check_netcdf(nc_put_vara_double(ncid_, time_varid_, &first, &n_records, times.data()),
                   "nc_put_vara(time)", part);
    }
    const double t = n_records > 0 ? times.back() : 0.0;
    // Its last kept record must be the checkpoint's (else it is another run's file).
    if (at.records > 0 && t != at.last_time_s)
      throw std::runtime_error("TimeSeriesWriter: cannot continue '" + path + "': its record " +
                               std::to_string(at.records) + " is at t = " + std::to_string(t) +
                               " s, the checkpoint's at " + std::to_string(at.last_time_s) +
                               " s (not the checkpointed run's output)");
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      int old_var = -1;
      check_netcdf(nc_inq_varid(old_id, columns_[c].name.c_str(), &old_var),
                   "nc_inq_varid(" + columns_[c].name + ")", path);
      const std::size_t width = columns_[c].count ? columns_[c].count : 1;
      buf.resize(at.records * width);
      const std::size_t start[2] = {0, 0}, count[2] = {at.records, width};
      if (at.records == 0) continue;
      check_netcdf(nc_get_vara_double(old_id, old_var, start, count, buf.data()),
                   "nc_get_vara_double(" + columns_[c].name + ")", path);
      check_netcdf(nc_put_vara_double(ncid_, varids_[c], start, count, buf.data()),
                   "nc_put_vara_double(" + columns_[c].name + ")", part);
    }
    check_netcdf(nc_sync(ncid_), "nc_sync", part);
  } catch (...) {
    nc_close(old_id);
    if (ncid_ >= 0) nc_close(ncid_);
    ncid_ = -1;
    std::remove(part.c_str());
    throw;
  }
  nc_close(old_id);
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    nc_close(ncid_);
    ncid_ = -1;
    throw std::runtime_error("TimeSeriesWriter: renaming '" + part + "' to '" + path +
                             "': " + std::strerror(errno));
  }
  records_ = at.records;
  last_time_ = at.last_time_s;
}

void TimeSeriesWriter::open_netcdf(const std::string& path) {
  check_netcdf(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid_), "nc_create", path);
  try {
    int time_dim = -1;
    check_netcdf(nc_def_dim(ncid_, "time", NC_UNLIMITED, &time_dim), "nc_def_dim(time)", path);
    check_netcdf(nc_def_var(ncid_, "time", NC_DOUBLE, 1, &time_dim, &time_varid_),
                 "nc_def_var(time)", path);
    put_text_attribute(ncid_, time_varid_, "units", "s", path);
    put_text_attribute(ncid_, time_varid_, "long_name", "simulation time since start", path);
    put_text_attribute(ncid_, time_varid_, "standard_name", "time", path);
    put_text_attribute(ncid_, time_varid_, "axis", "T", path);
    check_netcdf(nc_def_var_fill(ncid_, time_varid_, NC_FILL, &kNaN), "nc_def_var_fill(time)",
                 path);
    const std::size_t time_chunk = 512;
    check_netcdf(nc_def_var_chunking(ncid_, time_varid_, NC_CHUNKED, &time_chunk),
                 "nc_def_var_chunking(time)", path);

    // Vector dimensions, each with an integer coordinate variable 0..n-1.
    std::map<std::string, int> dim_ids;
    std::map<std::string, std::pair<int, std::size_t>> coord_vars;
    for (const auto& c : columns_) {
      if (c.count == 0 || dim_ids.count(c.dimension)) continue;
      int dim = -1, var = -1;
      check_netcdf(nc_def_dim(ncid_, c.dimension.c_str(), c.count, &dim),
                   "nc_def_dim(" + c.dimension + ")", path);
      check_netcdf(nc_def_var(ncid_, c.dimension.c_str(), NC_INT, 1, &dim, &var),
                   "nc_def_var(" + c.dimension + ")", path);
      put_text_attribute(ncid_, var, "long_name", c.dimension + " index (from 0)", path);
      put_text_attribute(ncid_, var, "units", "1", path);
      dim_ids[c.dimension] = dim;
      coord_vars[c.dimension] = {var, c.count};
    }
    for (const auto& c : columns_) {
      int dims[2] = {time_dim, c.count ? dim_ids[c.dimension] : -1};
      int var = -1;
      check_netcdf(nc_def_var(ncid_, c.name.c_str(), NC_DOUBLE, c.count ? 2 : 1, dims, &var),
                   "nc_def_var(" + c.name + ")", path);
      // About 4 KiB per chunk: small enough that a flush after every record stays cheap.
      const std::size_t width = c.count ? c.count : 1;
      const std::size_t chunks[2] = {std::max<std::size_t>(1, 512 / width), width};
      check_netcdf(nc_def_var_chunking(ncid_, var, NC_CHUNKED, chunks),
                   "nc_def_var_chunking(" + c.name + ")", path);
      check_netcdf(nc_def_var_fill(ncid_, var, NC_FILL, &kNaN), "nc_def_var_fill(" + c.name + ")",
                   path);
      put_text_attribute(ncid_, var, "long_name", c.long_name.empty() ? c.name : c.long_name, path);
      put_text_attribute(ncid_, var, "units", c.units, path);
      varids_.push_back(var);
    }
    put_text_attribute(ncid_, NC_GLOBAL, "Conventions", "CF-1.8", path);
    put_text_attribute(ncid_, NC_GLOBAL, "source", "vesvision", path);
    if (!options_.title.empty())
      put_text_attribute(ncid_, NC_GLOBAL, "title", options_.title, path);
    for (const auto& a : options_.attributes) {
      put_text_attribute(ncid_, NC_GLOBAL, a.first.c_str(), a.second, path);
    }
    check_netcdf(nc_enddef(ncid_), "nc_enddef", path);
    for (const auto& cv : coord_vars) {
      std::vector<int> index(cv.second.second);
      for (std::size_t i = 0; i < index.size(); ++i) index[i] = static_cast<int>(i);
      check_netcdf(nc_put_var_int(ncid_, cv.second.first, index.data()),
                   "nc_put_var_int(" + cv.first + ")", path);
    }
    check_netcdf(nc_sync(ncid_), "nc_sync", path);
  } catch (...) {
    nc_close(ncid_);
    ncid_ = -1;
    throw;
  }
}

std::size_t TimeSeriesWriter::column(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i].name == name) return i;
  }
  std::string list;
  for (const auto& c : columns_) list += (list.empty() ? "" : ", ") + c.name;
  throw std::invalid_argument("TimeSeriesWriter::column: no column '" + name +
                              "' (columns: " + list + ")");
}

void TimeSeriesWriter::set(std::size_t col, double value) {
  if (col >= columns_.size() || columns_[col].count != 0) {
    throw std::invalid_argument(
        "TimeSeriesWriter::set(" + std::to_string(col) + ", double): " +
        (col >= columns_.size()
             ? "no such column"
             : "column '" + columns_[col].name + "' is a vector; pass all its values"));
  }
  staged_[offsets_[col]] = value;
}

void TimeSeriesWriter::set(std::size_t col, const double* values, std::size_t count) {
  if (col >= columns_.size()) {
    throw std::invalid_argument("TimeSeriesWriter::set(" + std::to_string(col) +
                                ", values): no such column");
  }
  const std::size_t expected = columns_[col].count == 0 ? 1 : columns_[col].count;
  if (count != expected) {
    throw std::invalid_argument("TimeSeriesWriter::set: column '" + columns_[col].name +
                                "' takes " + std::to_string(expected) + " values, got " +
                                std::to_string(count));
  }
  std::copy(values, values + count, staged_.begin() + static_cast<std::ptrdiff_t>(offsets_[col]));
}

void TimeSeriesWriter::write_record(double time_s) {
  const std::string who = "TimeSeriesWriter::write_record(" + options_.base_path + "): ";
  if (closed_) throw std::logic_error(who + "the writer is closed");
  if (!std::isfinite(time_s) || (records_ > 0 && !(time_s > last_time_))) {
    throw std::invalid_argument(who + "time " + std::to_string(time_s) +
                                " s must be finite and after the previous record (" +
                                std::to_string(last_time_) + " s)");
  }
  if (csv_fd_ >= 0) {
    csv_line_.clear();
    append_number(csv_line_, time_s);
    for (double v : staged_) {
      csv_line_ += ',';
      append_number(csv_line_, v);
    }
    csv_line_ += '\n';
    // Whole records only: the buffered ones go out before this one would overflow the buffer,
    // the rest at the flush (one write(2) each time; a reader never sees part of a line).
    if (!csv_pending_.empty() && csv_pending_.size() + csv_line_.size() > kCsvBufferBytes) {
      write_csv_pending();
    }
    csv_pending_ += csv_line_;
  }
  if (ncid_ >= 0) {
    const std::string path = netcdf_path();
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      const std::size_t start[2] = {records_, 0};
      const std::size_t count[2] = {1, columns_[c].count ? columns_[c].count : 1};
      check_netcdf(nc_put_vara_double(ncid_, varids_[c], start, count, &staged_[offsets_[c]]),
                   "nc_put_vara_double(" + columns_[c].name + ")", path);
    }
    const std::size_t start = records_;
    check_netcdf(nc_put_var1_double(ncid_, time_varid_, &start, &time_s), "nc_put_var1(time)",
                 path);
  }
  ++records_;
  last_time_ = time_s;
  std::fill(staged_.begin(), staged_.end(), kNaN);
  if (records_ % static_cast<std::size_t>(options_.flush_every) == 0) flush();
}

void TimeSeriesWriter::flush() {
  if (closed_) return;
  if (csv_fd_ >= 0 && !csv_pending_.empty()) write_csv_pending();
  if (ncid_ >= 0) check_netcdf(nc_sync(ncid_), "nc_sync", netcdf_path());
}

void TimeSeriesWriter::close() {
  if (closed_) return;
  closed_ = true;
  std::string error;
  if (csv_fd_ >= 0) {
    try {
      if (!csv_pending_.empty()) write_csv_pending();
    } catch (const std::runtime_error& e) {
      error = e.what();
    }
    if (::close(csv_fd_) != 0 && error.empty()) {
      error = "closing '" + csv_path() + "': " + std::strerror(errno);
    }
    csv_fd_ = -1;
  }
  if (ncid_ >= 0) {
    const int status = nc_close(ncid_);
    ncid_ = -1;
    if (status != NC_NOERR && error.empty()) {
      error = "nc_close on '" + netcdf_path() + "': " + nc_strerror(status);
    }
  }
  if (!error.empty()) throw std::runtime_error("TimeSeriesWriter::close: " + error);
}

}  // namespace ves::io
