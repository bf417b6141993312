// Helpers shared by the libFuzzer harnesses (docs/fuzzing.md).
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace ves::fuzz {

// A path in the temporary directory ($TMPDIR; scripts/fuzz points it at /dev/shm), unique per
// process (parallel fuzzers do not share files) and per harness: "ves_fuzz_PID_NAME".
inline std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() /
          ("ves_fuzz_" + std::to_string(::getpid()) + "_" + name))
      .string();
}

// Writes the fuzzer's bytes to `path` as they are (a parser of files reads them from there).
inline void write_bytes(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write the input to %s\n", path.c_str());
    std::abort();
  }
}

// The parsers' promise: an error message names the input it is about (a file name, "command
// line", ...). A message that does not is a finding: abort, so libFuzzer keeps the input.
inline void require_mentions(std::string_view message, std::string_view what) {
  if (message.find(what) == std::string_view::npos) {
    std::fprintf(stderr, "fuzz: error message does not name '%.*s':\n%.*s\n",
                 static_cast<int>(what.size()), what.data(), static_cast<int>(message.size()),
                 message.data());
    std::abort();
  }
}

// Reads fixed-size values and short strings off the front of the fuzzer's bytes (for the
// structure-aware harnesses); past the end everything is zero / empty.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  std::uint8_t byte() { return pos_ < size_ ? data_[pos_++] : 0; }
  // A value in [0, n) (n >= 1).
  unsigned pick(unsigned n) { return n <= 1 ? 0 : byte() % n; }
  std::string string(std::size_t max_len) {
    const std::size_t len = std::min<std::size_t>(pick(static_cast<unsigned>(max_len) + 1),
                                                  size_ - std::min(pos_, size_));
    std::string out(reinterpret_cast<const char*>(data_ + pos_), len);
    pos_ += len;
    return out;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace ves::fuzz
