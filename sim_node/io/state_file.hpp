// Restartable state files (dump/restore): a netCDF-4 file of named double and
// int64 arrays, strings and scalar global attributes (e.g. a "model_signature" that detects a
// dump from a different model). Doubles round-trip bitwise (-0.0, subnormals, infinities, NaN).
//
// Writing is atomic: StateFileWriter writes PATH.part, and commit() closes it, fsyncs it and
// renames it over PATH, so a dump killed mid-way never replaces a previous good dump; an
// uncommitted writer removes PATH.part when destroyed. Every reading problem (missing file,
// truncated or corrupt file, a file that is not a vesvision state file, a missing variable, a
// wrong type or shape, a signature mismatch) is a StateFileError naming the file, the variable
// and the reason (with netCDF's nc_strerror message where netCDF reported it).
// Every file also carries a checksum of its contents (FNV-1a 64 over each variable's name,
// type, shape and bytes, in the order written, then each global attribute's name, type and
// value, in name order): a reader refuses a file whose contents do not match it (a bit flip or
// a file edited by hand), with kCorrupt. Files without the checksum (format version 1, written
// before it) are read without the check.
// Layout: docs/output_files.md. Used by the bodies engine's dump/restore
// (lua/engine_state_file.cpp) and by the run checkpoints of both engines
// (sim_node/app/checkpoint.hpp). Not thread-safe (netCDF is not): use from one thread.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace ves::io {

class StateFileError : public std::runtime_error {
 public:
  enum class Kind {
    kMissingFile,        // no such file
    kCorrupt,            // truncated, corrupt, or not netCDF at all
    kNotAStateFile,      // netCDF, but not written by StateFileWriter
    kMissingVariable,    // no variable / attribute of that name
    kTypeMismatch,       // e.g. asked for doubles, stored as int64
    kShapeMismatch,      // the stored shape differs from the expected one
    kSignatureMismatch,  // require_string_attribute failed (a file from a different model)
    kWriteFailed,        // creating, writing, committing
    kBadArgument,        // invalid name or shape passed by the caller
  };
  StateFileError(Kind kind, const std::string& message)
      : std::runtime_error(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

// Names: a letter or '_' first, then letters, digits, '_', '.', '-'.
class StateFileWriter {
 public:
  explicit StateFileWriter(std::string path);  // creates PATH.part (replacing a stale one)
  ~StateFileWriter();                          // not committed: close and remove PATH.part
  StateFileWriter(const StateFileWriter&) = delete;
  StateFileWriter& operator=(const StateFileWriter&) = delete;

  // An array with the given shape (row-major; empty shape = 1-D of values.size()); the product
  // of the shape must equal the number of values. Zero-length arrays are allowed.
  void put_doubles(const std::string& name, const std::vector<double>& values,
                   const std::vector<std::size_t>& shape = {});
  void put_doubles(const std::string& name, const double* values,
                   const std::vector<std::size_t>& shape);
  void put_int64s(const std::string& name, const std::vector<std::int64_t>& values,
                  const std::vector<std::size_t>& shape = {});
  void put_string(const std::string& name, const std::string& value);
  // Raw bytes (e.g. a flight algorithm's opaque state), stored as unsigned bytes.
  void put_bytes(const std::string& name, const std::vector<std::uint8_t>& values);

  // Scalar global attributes.
  void put_attribute(const std::string& name, double value);
  void put_attribute(const std::string& name, std::int64_t value);
  void put_attribute(const std::string& name, const std::string& value);
  void put_attribute(const std::string& name, const char* value) {
    put_attribute(name, std::string(value));
  }

  // Closes, fsyncs and atomically renames PATH.part to PATH. Further puts throw.
  // before_rename runs once the complete file is on disk, just before the rename (checkpoints
  // keep the previous file there under another name, see app/checkpoint.hpp).
  void commit(const std::function<void()>& before_rename = {});

  const std::string& path() const { return path_; }

 private:
  int define_array(const std::string& name, int nc_type, const std::vector<std::size_t>& shape,
                   std::size_t count);
  void hash_content(const std::string& name, int nc_type, const std::vector<std::size_t>& shape,
                    const void* data, std::size_t bytes);
  void check(int status, const std::string& operation) const;
  void check_open(const char* caller) const;

  std::string path_;
  std::string part_path_;
  int ncid_ = -1;
  std::uint64_t content_hash_ = 0xcbf29ce484222325ull;  // FNV-1a 64 offset basis
  // Variables defined but not yet written (commit() writes them after one nc_enddef).
  struct PendingData {
    int var;
    int nc_type;
    std::string name;
    std::string bytes;  // the values' bytes (text for strings)
  };
  std::vector<PendingData> pending_;
  // Global attributes put so far: name -> type and bytes (hashed in name order at commit).
  std::map<std::string, std::pair<int, std::string>> attributes_;
  void note_attribute(const std::string& name, int nc_type, const void* data, std::size_t n);
};

class StateFileReader {
 public:
  explicit StateFileReader(std::string path);
  ~StateFileReader();
  StateFileReader(const StateFileReader&) = delete;
  StateFileReader& operator=(const StateFileReader&) = delete;

  bool has_variable(const std::string& name) const;
  bool has_attribute(const std::string& name) const;
  std::vector<std::size_t> shape(const std::string& name) const;

  // Any shape (flattened, row-major), or checked against an expected shape.
  std::vector<double> get_doubles(const std::string& name) const;
  std::vector<double> get_doubles(const std::string& name,
                                  const std::vector<std::size_t>& expected_shape) const;
  // Into a caller buffer of exactly `count` values (the stored array must hold `count`).
  void get_doubles(const std::string& name, double* out, std::size_t count) const;
  std::vector<std::int64_t> get_int64s(const std::string& name) const;
  std::vector<std::int64_t> get_int64s(const std::string& name,
                                       const std::vector<std::size_t>& expected_shape) const;
  std::string get_string(const std::string& name) const;
  std::vector<std::uint8_t> get_bytes(const std::string& name) const;

  double get_double_attribute(const std::string& name) const;
  std::int64_t get_int64_attribute(const std::string& name) const;
  std::string get_string_attribute(const std::string& name) const;

  // Throws kSignatureMismatch unless the string attribute `name` equals `expected`
  // (the message shows both), kMissingVariable when it is absent.
  void require_string_attribute(const std::string& name, const std::string& expected) const;

  const std::string& path() const { return path_; }

 private:
  int varid(const std::string& name, int expected_type, const char* caller) const;
  // Recomputes the content checksum and throws kCorrupt when it differs from the stored one.
  void verify_content_hash() const;
  std::size_t element_count(int var) const;
  void check(int status, const std::string& operation) const;

  std::string path_;
  int ncid_ = -1;
};

}  // namespace ves::io
