// See state_file.hpp and docs/output_files.md.
#include "io/state_file.hpp"

#include <fcntl.h>
#include <netcdf.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "physics/common/fnv1a.hpp"

namespace ves::io {

namespace {

// Written into every state file; a file without them was not written by StateFileWriter.
constexpr const char* kFormatAttribute = "vesvision_state_format";
constexpr const char* kFormatName = "vesvision-state";
constexpr const char* kVersionAttribute = "vesvision_state_version";
constexpr long long kFormatVersion = 2;  // 2: content checksum
constexpr const char* kHashAttribute = "vesvision_content_fnv1a64";

// The part of the content checksum one variable adds: name, type, shape, then its bytes.
std::uint64_t hash_variable(std::uint64_t start, const std::string& name, int nc_type,
                            const std::vector<std::size_t>& shape, const void* data,
                            std::size_t bytes) {
  Fnv1a64 h(start);
  h.add_bytes(name.data(), name.size() + 1);
  h.add_value(static_cast<std::int64_t>(nc_type));
  for (std::size_t n : shape) h.add_value(static_cast<std::uint64_t>(n));
  h.add_bytes(data, bytes);
  return h.value();
}

using Kind = StateFileError::Kind;

bool valid_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  for (char c : s) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-')) {
      return false;
    }
  }
  return true;
}

std::string shape_text(const std::vector<std::size_t>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) s += (i ? ", " : "") + std::to_string(shape[i]);
  return s + ")";
}

const char* type_text(int nc_type) {
  switch (nc_type) {
    case NC_DOUBLE:
      return "double";
    case NC_INT64:
      return "int64";
    case NC_STRING:
      return "string";
    case NC_CHAR:
      return "text";
    case NC_UBYTE:
      return "bytes";
    default:
      return "other";
  }
}

// fsync a file or directory by path; returns errno or 0.
int fsync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return errno;
  const int rc = ::fsync(fd);
  const int err = rc == 0 ? 0 : errno;
  ::close(fd);
  return err;
}

}  // namespace

// ---- Writer -------------------------------------------------------------------------------

StateFileWriter::StateFileWriter(std::string path)
    : path_(std::move(path)), part_path_(path_ + ".part") {
  if (path_.empty()) throw StateFileError(Kind::kBadArgument, "StateFileWriter: empty path");
  check(nc_create(part_path_.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid_), "nc_create");
  // NOFILL: every variable is written completely right after it is defined.
  int old_mode = 0;
  check(nc_set_fill(ncid_, NC_NOFILL, &old_mode), "nc_set_fill");
  check(nc_put_att_text(ncid_, NC_GLOBAL, kFormatAttribute, std::strlen(kFormatName), kFormatName),
        "nc_put_att_text(format)");
  check(nc_put_att_longlong(ncid_, NC_GLOBAL, kVersionAttribute, NC_INT64, 1, &kFormatVersion),
        "nc_put_att(version)");
}

StateFileWriter::~StateFileWriter() {
  if (ncid_ >= 0) {
    nc_close(ncid_);
    std::remove(part_path_.c_str());
  }
}

void StateFileWriter::check(int status, const std::string& operation) const {
  if (status == NC_NOERR) return;
  throw StateFileError(Kind::kWriteFailed, "StateFileWriter: " + operation + " on '" + part_path_ +
                                               "': " + nc_strerror(status));
}

void StateFileWriter::check_open(const char* caller) const {
  if (ncid_ < 0) {
    throw StateFileError(Kind::kBadArgument, std::string("StateFileWriter::") + caller + "('" +
                                                 path_ + "'): already committed");
  }
}

int StateFileWriter::define_array(const std::string& name, int nc_type,
                                  const std::vector<std::size_t>& shape_in, std::size_t count) {
  const std::string who = "StateFileWriter::put '" + name + "' in '" + path_ + "': ";
  if (!valid_name(name)) {
    throw StateFileError(Kind::kBadArgument, who + "invalid name (letters, digits, _ . -)");
  }
  const std::vector<std::size_t> shape =
      shape_in.empty() ? std::vector<std::size_t>{count} : shape_in;
  std::size_t product = 1;
  for (std::size_t n : shape) product *= n;
  if (product != count || shape.size() > NC_MAX_VAR_DIMS) {
    throw StateFileError(Kind::kBadArgument, who + "shape " + shape_text(shape) + " holds " +
                                                 std::to_string(product) + " values, but " +
                                                 std::to_string(count) + " were given");
  }
  int existing = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &existing) == NC_NOERR) {
    throw StateFileError(Kind::kBadArgument, who + "a variable of that name was already written");
  }
  // The file stays in define mode until commit(): defining every variable first and writing
  // them all after one nc_enddef is many times faster than a define/write cycle per variable.
  // Dimensions are shared by length and position ("n30_0"): each one is an HDF5 dataset of its
  // own, so one per variable would double the file's objects and its write time.
  std::vector<int> dims(shape.size());
  for (std::size_t i = 0; i < shape.size(); ++i) {
    const std::string dim_name = "n" + std::to_string(shape[i]) + "_" + std::to_string(i);
    if (nc_inq_dimid(ncid_, dim_name.c_str(), &dims[i]) == NC_NOERR) continue;
    // A zero length would mean NC_UNLIMITED; netCDF-4 allows several unlimited dimensions, and
    // one that is never written has length 0, which is what an empty array needs.
    check(nc_def_dim(ncid_, dim_name.c_str(), shape[i], &dims[i]), "nc_def_dim(" + dim_name + ")");
  }
  int var = -1;
  check(nc_def_var(ncid_, name.c_str(), nc_type, static_cast<int>(dims.size()), dims.data(), &var),
        "nc_def_var(" + name + ")");
  return var;
}

void StateFileWriter::put_doubles(const std::string& name, const std::vector<double>& values,
                                  const std::vector<std::size_t>& shape) {
  if (shape.empty()) {
    put_doubles(name, values.data(), {values.size()});
  } else {
    std::size_t product = 1;
    for (std::size_t n : shape) product *= n;
    if (product != values.size()) {
      throw StateFileError(Kind::kBadArgument, "StateFileWriter::put_doubles '" + name +
                                                   "': shape " + shape_text(shape) +
                                                   " does not hold " +
                                                   std::to_string(values.size()) + " values");
    }
    put_doubles(name, values.data(), shape);
  }
}

void StateFileWriter::put_doubles(const std::string& name, const double* values,
                                  const std::vector<std::size_t>& shape) {
  check_open("put_doubles");
  std::size_t count = 1;
  for (std::size_t n : shape) count *= n;
  const int var = define_array(name, NC_DOUBLE, shape, count);
  if (count > 0)
    pending_.push_back(
        {var, NC_DOUBLE, name,
         std::string(reinterpret_cast<const char*>(values), count * sizeof(double))});
  hash_content(name, NC_DOUBLE, shape.empty() ? std::vector<std::size_t>{count} : shape, values,
               count * sizeof(double));
}

void StateFileWriter::hash_content(const std::string& name, int nc_type,
                                   const std::vector<std::size_t>& shape, const void* data,
                                   std::size_t bytes) {
  content_hash_ = hash_variable(content_hash_, name, nc_type, shape, data, bytes);
}

void StateFileWriter::put_bytes(const std::string& name, const std::vector<std::uint8_t>& values) {
  check_open("put_bytes");
  const int var = define_array(name, NC_UBYTE, {}, values.size());
  if (!values.empty())
    pending_.push_back({var, NC_UBYTE, name, std::string(values.begin(), values.end())});
  hash_content(name, NC_UBYTE, {values.size()}, values.data(), values.size());
}

void StateFileWriter::put_int64s(const std::string& name, const std::vector<std::int64_t>& values,
                                 const std::vector<std::size_t>& shape) {
  check_open("put_int64s");
  const int var = define_array(name, NC_INT64, shape, values.size());
  std::vector<long long> bits(values.begin(), values.end());
  if (!values.empty())
    pending_.push_back(
        {var, NC_INT64, name,
         std::string(reinterpret_cast<const char*>(bits.data()), bits.size() * sizeof(long long))});
  hash_content(name, NC_INT64, shape.empty() ? std::vector<std::size_t>{values.size()} : shape,
               bits.data(), bits.size() * sizeof(long long));
}

void StateFileWriter::put_string(const std::string& name, const std::string& value) {
  check_open("put_string");
  if (!valid_name(name)) {
    throw StateFileError(Kind::kBadArgument,
                         "StateFileWriter::put_string: invalid name '" + name + "'");
  }
  if (value.find('\0') != std::string::npos) {
    throw StateFileError(Kind::kBadArgument,
                         "StateFileWriter::put_string '" + name + "': the value contains NUL");
  }
  int existing = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &existing) == NC_NOERR) {
    throw StateFileError(Kind::kBadArgument, "StateFileWriter::put_string '" + name +
                                                 "': a variable of that name was already written");
  }
  int var = -1;
  check(nc_def_var(ncid_, name.c_str(), NC_STRING, 0, nullptr, &var), "nc_def_var(" + name + ")");
  pending_.push_back({var, NC_STRING, name, value});
  hash_content(name, NC_STRING, {}, value.data(), value.size());
}

void StateFileWriter::note_attribute(const std::string& name, int nc_type, const void* data,
                                     std::size_t n) {
  attributes_[name] = {nc_type, std::string(static_cast<const char*>(data), n)};
}

namespace {
// The attributes' part of the content checksum: name, type and bytes, in name order.
std::uint64_t hash_attributes(std::uint64_t h,
                              const std::map<std::string, std::pair<int, std::string>>& attrs) {
  for (const auto& [name, value] : attrs)
    h = hash_variable(h, name, value.first, {}, value.second.data(), value.second.size());
  return h;
}
}  // namespace

void StateFileWriter::put_attribute(const std::string& name, double value) {
  check_open("put_attribute");
  note_attribute(name, NC_DOUBLE, &value, sizeof value);
  if (!valid_name(name))
    throw StateFileError(Kind::kBadArgument, "StateFileWriter: bad attribute name '" + name + "'");
  check(nc_put_att_double(ncid_, NC_GLOBAL, name.c_str(), NC_DOUBLE, 1, &value),
        "nc_put_att_double(" + name + ")");
}

void StateFileWriter::put_attribute(const std::string& name, std::int64_t value) {
  check_open("put_attribute");
  if (!valid_name(name))
    throw StateFileError(Kind::kBadArgument, "StateFileWriter: bad attribute name '" + name + "'");
  const long long v = value;
  note_attribute(name, NC_INT64, &v, sizeof v);
  check(nc_put_att_longlong(ncid_, NC_GLOBAL, name.c_str(), NC_INT64, 1, &v),
        "nc_put_att_longlong(" + name + ")");
}

void StateFileWriter::put_attribute(const std::string& name, const std::string& value) {
  check_open("put_attribute");
  if (!valid_name(name))
    throw StateFileError(Kind::kBadArgument, "StateFileWriter: bad attribute name '" + name + "'");
  note_attribute(name, NC_CHAR, value.data(), value.size());
  check(nc_put_att_text(ncid_, NC_GLOBAL, name.c_str(), value.size(), value.c_str()),
        "nc_put_att_text(" + name + ")");
}

void StateFileWriter::commit(const std::function<void()>& before_rename) {
  check_open("commit");
  const long long hash = static_cast<long long>(hash_attributes(content_hash_, attributes_));
  check(nc_put_att_longlong(ncid_, NC_GLOBAL, kHashAttribute, NC_INT64, 1, &hash),
        "nc_put_att(checksum)");
  try {
    check(nc_enddef(ncid_), "nc_enddef");
    for (const PendingData& d : pending_) {
      switch (d.nc_type) {
        case NC_DOUBLE:
          check(nc_put_var_double(ncid_, d.var, reinterpret_cast<const double*>(d.bytes.data())),
                "nc_put_var_double(" + d.name + ")");
          break;
        case NC_INT64:
          check(
              nc_put_var_longlong(ncid_, d.var, reinterpret_cast<const long long*>(d.bytes.data())),
              "nc_put_var_longlong(" + d.name + ")");
          break;
        case NC_UBYTE:
          check(nc_put_var_uchar(ncid_, d.var,
                                 reinterpret_cast<const unsigned char*>(d.bytes.data())),
                "nc_put_var_uchar(" + d.name + ")");
          break;
        default: {
          const char* text = d.bytes.c_str();
          check(nc_put_var_string(ncid_, d.var, &text), "nc_put_var_string(" + d.name + ")");
        }
      }
    }
  } catch (...) {
    nc_close(ncid_);
    ncid_ = -1;
    std::remove(part_path_.c_str());
    throw;
  }
  pending_.clear();
  const int status = nc_close(ncid_);
  ncid_ = -1;
  if (status != NC_NOERR) {
    std::remove(part_path_.c_str());
    check(status, "nc_close");
  }
  // Data on disk before the rename makes it visible; then the directory entry itself.
  if (const int err = fsync_path(part_path_, O_RDONLY)) {
    std::remove(part_path_.c_str());
    throw StateFileError(Kind::kWriteFailed, "StateFileWriter::commit: fsync '" + part_path_ +
                                                 "': " + std::strerror(err));
  }
  if (before_rename) before_rename();
  if (std::rename(part_path_.c_str(), path_.c_str()) != 0) {
    const int err = errno;
    std::remove(part_path_.c_str());
    throw StateFileError(Kind::kWriteFailed, "StateFileWriter::commit: rename '" + part_path_ +
                                                 "' to '" + path_ + "': " + std::strerror(err));
  }
  const std::size_t slash = path_.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path_.substr(0, slash + 1);
  fsync_path(dir, O_RDONLY | O_DIRECTORY);  // best effort: some file systems refuse it
}

// ---- Reader -------------------------------------------------------------------------------

StateFileReader::StateFileReader(std::string path) : path_(std::move(path)) {
  struct stat st {};
  if (::stat(path_.c_str(), &st) != 0) {
    throw StateFileError(Kind::kMissingFile, "state file '" + path_ + "': " + std::strerror(errno));
  }
  const int status = nc_open(path_.c_str(), NC_NOWRITE, &ncid_);
  if (status != NC_NOERR) {
    ncid_ = -1;
    throw StateFileError(Kind::kCorrupt, "state file '" + path_ +
                                             "' cannot be read (truncated, corrupt or not "
                                             "netCDF-4): " +
                                             nc_strerror(status));
  }
  nc_type type = NC_NAT;
  std::size_t len = 0;
  std::string format;
  if (nc_inq_att(ncid_, NC_GLOBAL, kFormatAttribute, &type, &len) == NC_NOERR && type == NC_CHAR) {
    format.resize(len);
    if (nc_get_att_text(ncid_, NC_GLOBAL, kFormatAttribute, format.data()) != NC_NOERR)
      format.clear();
  }
  if (format != kFormatName) {
    nc_close(ncid_);
    ncid_ = -1;
    throw StateFileError(Kind::kNotAStateFile,
                         "'" + path_ + "' is a netCDF file but not a vesvision state file (no " +
                             kFormatAttribute + " = \"" + kFormatName + "\" attribute)");
  }
  long long version = 0;
  if (nc_get_att_longlong(ncid_, NC_GLOBAL, kVersionAttribute, &version) != NC_NOERR ||
      version > kFormatVersion) {
    nc_close(ncid_);
    ncid_ = -1;
    throw StateFileError(Kind::kNotAStateFile, "state file '" + path_ + "' has format version " +
                                                   std::to_string(version) +
                                                   "; this program reads up to version " +
                                                   std::to_string(kFormatVersion));
  }
  if (has_attribute(kHashAttribute) || version >= 2) {
    try {
      verify_content_hash();
    } catch (...) {
      nc_close(ncid_);
      ncid_ = -1;
      throw;
    }
  }
}

void StateFileReader::verify_content_hash() const {
  long long stored = 0;
  if (nc_get_att_longlong(ncid_, NC_GLOBAL, kHashAttribute, &stored) != NC_NOERR)
    throw StateFileError(Kind::kCorrupt, "state file '" + path_ + "' has no " + kHashAttribute +
                                             " attribute (an incomplete or edited file)");
  int nvars = 0;
  check(nc_inq_nvars(ncid_, &nvars), "nc_inq_nvars");
  std::uint64_t h = Fnv1a64::kOffsetBasis;
  for (int var = 0; var < nvars; ++var) {  // variable ids follow the order of writing
    char name_buf[NC_MAX_NAME + 1] = {0};
    check(nc_inq_varname(ncid_, var, name_buf), "nc_inq_varname");
    const std::string name = name_buf;
    nc_type type = NC_NAT;
    check(nc_inq_vartype(ncid_, var, &type), "nc_inq_vartype(" + name + ")");
    if (type == NC_STRING) {
      const std::string text = get_string(name);
      h = hash_variable(h, name, NC_STRING, {}, text.data(), text.size());
      continue;
    }
    const std::vector<std::size_t> dims = shape(name);
    const std::size_t count = element_count(var);
    if (type == NC_DOUBLE) {
      std::vector<double> v(count);
      if (count) check(nc_get_var_double(ncid_, var, v.data()), "nc_get_var_double(" + name + ")");
      h = hash_variable(h, name, NC_DOUBLE, dims, v.data(), count * sizeof(double));
    } else if (type == NC_INT64) {
      std::vector<long long> v(count);
      if (count)
        check(nc_get_var_longlong(ncid_, var, v.data()), "nc_get_var_longlong(" + name + ")");
      h = hash_variable(h, name, NC_INT64, dims, v.data(), count * sizeof(long long));
    } else if (type == NC_UBYTE) {
      std::vector<unsigned char> v(count);
      if (count) check(nc_get_var_uchar(ncid_, var, v.data()), "nc_get_var_uchar(" + name + ")");
      h = hash_variable(h, name, NC_UBYTE, dims, v.data(), count);
    } else {
      throw StateFileError(Kind::kCorrupt, "state file '" + path_ + "': variable '" + name +
                                               "' has a type no vesvision state file uses");
    }
  }
  // Global attributes other than the format marker, its version and the checksum itself.
  int natts = 0;
  check(nc_inq_natts(ncid_, &natts), "nc_inq_natts");
  std::map<std::string, std::pair<int, std::string>> attrs;
  for (int a = 0; a < natts; ++a) {
    char name_buf[NC_MAX_NAME + 1] = {0};
    check(nc_inq_attname(ncid_, NC_GLOBAL, a, name_buf), "nc_inq_attname");
    const std::string name = name_buf;
    if (name == kFormatAttribute || name == kVersionAttribute || name == kHashAttribute) continue;
    nc_type type = NC_NAT;
    std::size_t len = 0;
    check(nc_inq_att(ncid_, NC_GLOBAL, name.c_str(), &type, &len), "nc_inq_att(" + name + ")");
    std::string bytes;
    if (type == NC_CHAR) {
      bytes.resize(len);
      if (len) check(nc_get_att_text(ncid_, NC_GLOBAL, name.c_str(), bytes.data()), "nc_get_att");
    } else if (type == NC_DOUBLE && len == 1) {
      double v = 0;
      check(nc_get_att_double(ncid_, NC_GLOBAL, name.c_str(), &v), "nc_get_att");
      bytes.assign(reinterpret_cast<const char*>(&v), sizeof v);
    } else if (type == NC_INT64 && len == 1) {
      long long v = 0;
      check(nc_get_att_longlong(ncid_, NC_GLOBAL, name.c_str(), &v), "nc_get_att");
      bytes.assign(reinterpret_cast<const char*>(&v), sizeof v);
    } else {
      throw StateFileError(Kind::kCorrupt, "state file '" + path_ + "': attribute '" + name +
                                               "' has a type no vesvision state file uses");
    }
    attrs[name] = {type, bytes};
  }
  h = hash_attributes(h, attrs);
  if (static_cast<long long>(h) != stored)
    throw StateFileError(Kind::kCorrupt, "state file '" + path_ +
                                             "': its contents do not match its checksum (the "
                                             "file is corrupted or was edited); refusing it");
}

StateFileReader::~StateFileReader() {
  if (ncid_ >= 0) nc_close(ncid_);
}

void StateFileReader::check(int status, const std::string& operation) const {
  if (status == NC_NOERR) return;
  throw StateFileError(Kind::kCorrupt, "state file '" + path_ + "': " + operation + ": " +
                                           nc_strerror(status) + " (truncated or corrupt file?)");
}

bool StateFileReader::has_variable(const std::string& name) const {
  int var = -1;
  return nc_inq_varid(ncid_, name.c_str(), &var) == NC_NOERR;
}

bool StateFileReader::has_attribute(const std::string& name) const {
  int id = -1;
  return nc_inq_attid(ncid_, NC_GLOBAL, name.c_str(), &id) == NC_NOERR;
}

int StateFileReader::varid(const std::string& name, int expected_type, const char* caller) const {
  int var = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &var) != NC_NOERR) {
    throw StateFileError(Kind::kMissingVariable, std::string("StateFileReader::") + caller +
                                                     ": state file '" + path_ +
                                                     "' has no variable '" + name + "'");
  }
  nc_type type = NC_NAT;
  check(nc_inq_vartype(ncid_, var, &type), "nc_inq_vartype(" + name + ")");
  if (type != expected_type) {
    throw StateFileError(Kind::kTypeMismatch, std::string("StateFileReader::") + caller +
                                                  ": variable '" + name + "' in '" + path_ +
                                                  "' is " + type_text(type) + ", not " +
                                                  type_text(expected_type));
  }
  return var;
}

std::vector<std::size_t> StateFileReader::shape(const std::string& name) const {
  int var = -1;
  if (nc_inq_varid(ncid_, name.c_str(), &var) != NC_NOERR) {
    throw StateFileError(Kind::kMissingVariable, "StateFileReader::shape: state file '" + path_ +
                                                     "' has no variable '" + name + "'");
  }
  int ndims = 0;
  check(nc_inq_varndims(ncid_, var, &ndims), "nc_inq_varndims(" + name + ")");
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  check(nc_inq_vardimid(ncid_, var, dims.data()), "nc_inq_vardimid(" + name + ")");
  std::vector<std::size_t> result(dims.size());
  for (std::size_t i = 0; i < dims.size(); ++i) {
    check(nc_inq_dimlen(ncid_, dims[i], &result[i]), "nc_inq_dimlen(" + name + ")");
  }
  return result;
}

std::size_t StateFileReader::element_count(int var) const {
  int ndims = 0;
  check(nc_inq_varndims(ncid_, var, &ndims), "nc_inq_varndims");
  std::vector<int> dims(static_cast<std::size_t>(ndims));
  check(nc_inq_vardimid(ncid_, var, dims.data()), "nc_inq_vardimid");
  std::size_t count = 1;
  for (int d : dims) {
    std::size_t len = 0;
    check(nc_inq_dimlen(ncid_, d, &len), "nc_inq_dimlen");
    count *= len;
  }
  return count;
}

std::vector<double> StateFileReader::get_doubles(const std::string& name) const {
  const int var = varid(name, NC_DOUBLE, "get_doubles");
  std::vector<double> values(element_count(var));
  if (!values.empty())
    check(nc_get_var_double(ncid_, var, values.data()), "nc_get_var_double(" + name + ")");
  return values;
}

std::vector<double> StateFileReader::get_doubles(
    const std::string& name, const std::vector<std::size_t>& expected_shape) const {
  varid(name, NC_DOUBLE, "get_doubles");
  const auto stored = shape(name);
  if (stored != expected_shape) {
    throw StateFileError(Kind::kShapeMismatch, "StateFileReader::get_doubles: variable '" + name +
                                                   "' in '" + path_ + "' has shape " +
                                                   shape_text(stored) + ", expected " +
                                                   shape_text(expected_shape));
  }
  return get_doubles(name);
}

void StateFileReader::get_doubles(const std::string& name, double* out, std::size_t count) const {
  const int var = varid(name, NC_DOUBLE, "get_doubles");
  const std::size_t stored = element_count(var);
  if (stored != count) {
    throw StateFileError(Kind::kShapeMismatch, "StateFileReader::get_doubles: variable '" + name +
                                                   "' in '" + path_ + "' holds " +
                                                   std::to_string(stored) + " values, expected " +
                                                   std::to_string(count));
  }
  if (count > 0) check(nc_get_var_double(ncid_, var, out), "nc_get_var_double(" + name + ")");
}

std::vector<std::int64_t> StateFileReader::get_int64s(const std::string& name) const {
  const int var = varid(name, NC_INT64, "get_int64s");
  std::vector<long long> buffer(element_count(var));
  if (!buffer.empty())
    check(nc_get_var_longlong(ncid_, var, buffer.data()), "nc_get_var_longlong(" + name + ")");
  return std::vector<std::int64_t>(buffer.begin(), buffer.end());
}

std::vector<std::int64_t> StateFileReader::get_int64s(
    const std::string& name, const std::vector<std::size_t>& expected_shape) const {
  varid(name, NC_INT64, "get_int64s");
  const auto stored = shape(name);
  if (stored != expected_shape) {
    throw StateFileError(Kind::kShapeMismatch, "StateFileReader::get_int64s: variable '" + name +
                                                   "' in '" + path_ + "' has shape " +
                                                   shape_text(stored) + ", expected " +
                                                   shape_text(expected_shape));
  }
  return get_int64s(name);
}

std::string StateFileReader::get_string(const std::string& name) const {
  const int var = varid(name, NC_STRING, "get_string");
  char* text = nullptr;
  check(nc_get_var_string(ncid_, var, &text), "nc_get_var_string(" + name + ")");
  std::string value = text ? text : "";
  nc_free_string(1, &text);
  return value;
}

std::vector<std::uint8_t> StateFileReader::get_bytes(const std::string& name) const {
  const int var = varid(name, NC_UBYTE, "get_bytes");
  std::vector<std::uint8_t> values(element_count(var));
  if (!values.empty())
    check(nc_get_var_uchar(ncid_, var, values.data()), "nc_get_var_uchar(" + name + ")");
  return values;
}

namespace {
[[noreturn]] void missing_attribute(const std::string& path, const std::string& name,
                                    const char* caller) {
  throw StateFileError(Kind::kMissingVariable, std::string("StateFileReader::") + caller +
                                                   ": state file '" + path +
                                                   "' has no attribute '" + name + "'");
}
}  // namespace

double StateFileReader::get_double_attribute(const std::string& name) const {
  nc_type type = NC_NAT;
  std::size_t len = 0;
  if (nc_inq_att(ncid_, NC_GLOBAL, name.c_str(), &type, &len) != NC_NOERR) {
    missing_attribute(path_, name, "get_double_attribute");
  }
  if (type != NC_DOUBLE || len != 1) {
    throw StateFileError(Kind::kTypeMismatch, "StateFileReader::get_double_attribute: '" + name +
                                                  "' in '" + path_ + "' is not one double");
  }
  double v = 0.0;
  check(nc_get_att_double(ncid_, NC_GLOBAL, name.c_str(), &v), "nc_get_att_double(" + name + ")");
  return v;
}

std::int64_t StateFileReader::get_int64_attribute(const std::string& name) const {
  nc_type type = NC_NAT;
  std::size_t len = 0;
  if (nc_inq_att(ncid_, NC_GLOBAL, name.c_str(), &type, &len) != NC_NOERR) {
    missing_attribute(path_, name, "get_int64_attribute");
  }
  if (type != NC_INT64 || len != 1) {
    throw StateFileError(Kind::kTypeMismatch, "StateFileReader::get_int64_attribute: '" + name +
                                                  "' in '" + path_ + "' is not one int64");
  }
  long long v = 0;
  check(nc_get_att_longlong(ncid_, NC_GLOBAL, name.c_str(), &v),
        "nc_get_att_longlong(" + name + ")");
  return v;
}

std::string StateFileReader::get_string_attribute(const std::string& name) const {
  nc_type type = NC_NAT;
  std::size_t len = 0;
  if (nc_inq_att(ncid_, NC_GLOBAL, name.c_str(), &type, &len) != NC_NOERR) {
    missing_attribute(path_, name, "get_string_attribute");
  }
  if (type != NC_CHAR) {
    throw StateFileError(Kind::kTypeMismatch, "StateFileReader::get_string_attribute: '" + name +
                                                  "' in '" + path_ + "' is not text");
  }
  std::string v(len, '\0');
  if (len > 0)
    check(nc_get_att_text(ncid_, NC_GLOBAL, name.c_str(), v.data()),
          "nc_get_att_text(" + name + ")");
  return v;
}

void StateFileReader::require_string_attribute(const std::string& name,
                                               const std::string& expected) const {
  const std::string found = get_string_attribute(name);
  if (found != expected) {
    throw StateFileError(Kind::kSignatureMismatch, "state file '" + path_ + "' has " + name +
                                                       " \"" + found + "\", expected \"" +
                                                       expected +
                                                       "\" (was it written by a different model?)");
  }
}

}  // namespace ves::io
