// OMNI 1-minute readers (formats described in omni_reader.hpp).
#include "environment/omni_reader.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>
#include <string_view>

#include "environment/solar_wind_epoch.hpp"

namespace ves {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kKm = 1.0e3;      // [m/km]
constexpr double kPerCm3 = 1.0e6;  // [1/m^3 per 1/cm^3]

// The size of a regular file [bytes]; the maximum for anything else (a pipe, an error).
std::uintmax_t file_bytes(const std::string& path) {
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(path, error);
  return error ? std::numeric_limits<std::uintmax_t>::max() - 1 : bytes;
}

// Calls `on_line(line_view, line_number)` for every line of a file, reading it in chunks so that
// a 158 MB yearly file never sits in memory whole.
template <typename OnLine>
void for_each_line(const std::string& path, const char* what, OnLine&& on_line) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file(std::fopen(path.c_str(), "rb"),
                                                       &std::fclose);
  if (!file) {
    throw std::runtime_error(std::string(what) + ": cannot open '" + path + "'");
  }
  // 1 MiB chunks; a smaller file gets a buffer of its own size.
  const std::size_t chunk_bytes = static_cast<std::size_t>(
      std::min<std::uintmax_t>(std::uintmax_t{1} << 20, file_bytes(path) + 1));
  std::string buffer;
  std::string chunk(chunk_bytes, '\0');
  long line_number = 0;
  for (;;) {
    const std::size_t got = std::fread(chunk.data(), 1, chunk_bytes, file.get());
    if (got == 0 && std::ferror(file.get())) {
      throw std::runtime_error(std::string(what) + ": read error in '" + path + "'");
    }
    buffer.append(chunk.data(), got);
    const bool at_end = got < chunk_bytes;
    std::size_t begin = 0;
    for (;;) {
      const std::size_t newline = buffer.find('\n', begin);
      if (newline == std::string::npos) break;
      std::string_view line(buffer.data() + begin, newline - begin);
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      on_line(line, ++line_number);
      begin = newline + 1;
    }
    buffer.erase(0, begin);
    if (at_end) {
      if (!buffer.empty()) {  // last line without a newline
        std::string_view line(buffer);
        if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
        on_line(line, ++line_number);
      }
      return;
    }
  }
}

// How many records to reserve for a file: `cap` (a year or a month of minutes) at most, and no
// more than the file can hold at `min_record_bytes` a line (a small file reserves little).
std::size_t records_to_reserve(const std::string& path, std::size_t min_record_bytes,
                               std::size_t cap) {
  return static_cast<std::size_t>(
      std::min<std::uintmax_t>(cap, file_bytes(path) / min_record_bytes + 1));
}

bool is_blank(std::string_view text) {
  for (char c : text) {
    if (c != ' ' && c != '\t') return false;
  }
  return true;
}

std::string_view trim(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

[[noreturn]] void fail(const std::string& path, long line_number, const std::string& why) {
  throw OmniFormatError(path + ":" + std::to_string(line_number) + ": " + why);
}

// Parses the whole of `text` as a number; returns false if it is not one.
template <typename T>
bool parse_number(std::string_view text, T& value) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const auto result = std::from_chars(first, last, value);
  return result.ec == std::errc() && result.ptr == last;
}

// --- HRO ASCII -------------------------------------------------------------------------------

// Field widths of the HRO Fortran format, fields 1..46.
constexpr std::array<int, 46> kHroWidths = {4, 4, 3, 3, 3, 3, 4, 4, 4, 7, 7, 6, 7,  // 1-13
                                            8, 8, 8, 8, 8, 8, 8, 8,                 // 14-21 8F8.2
                                            8, 8, 8, 8,                             // 22-25 4F8.1
                                            7, 9, 6, 7, 7, 6,                       // 26-31
                                            8, 8, 8, 8, 8, 8,                       // 32-37 6F8.2
                                            6, 6, 6, 6, 6, 6, 6,                    // 38-44 7I6
                                            7, 5};                                  // 45-46

constexpr std::array<int, 47> hro_offsets() {
  std::array<int, 47> offsets{};
  for (std::size_t i = 0; i < kHroWidths.size(); ++i) offsets[i + 1] = offsets[i] + kHroWidths[i];
  return offsets;
}
constexpr std::array<int, 47> kHroOffsets = hro_offsets();
constexpr int kHroRecordLength = kHroOffsets[46];
static_assert(kHroRecordLength == 299, "the HRO 1-min record has 299 characters");

struct HroField {
  int number;  // 1-based field number
  const char* name;
};
constexpr HroField kYear{1, "year"}, kDoy{2, "day of year"}, kHour{3, "hour"}, kMinute{4, "minute"},
    kSpeed{22, "flow speed"}, kVx{23, "Vx GSE"}, kVy{24, "Vy GSE"}, kVz{25, "Vz GSE"},
    kDensity{26, "proton density"};

template <typename T>
T hro_field(std::string_view line, HroField field, const std::string& path, long line_number) {
  const int begin = kHroOffsets[field.number - 1];
  const std::string_view text = trim(line.substr(begin, kHroWidths[field.number - 1]));
  T value{};
  if (!parse_number(text, value)) {
    fail(path, line_number,
         "field " + std::to_string(field.number) + " (" + field.name + ", columns " +
             std::to_string(begin + 1) + "-" +
             std::to_string(begin + kHroWidths[field.number - 1]) + ") is not a number: '" +
             std::string(line.substr(begin, kHroWidths[field.number - 1])) + "'");
  }
  return value;
}

}  // namespace

std::vector<OmniRecord> read_omni_hro_file(const std::string& path) {
  std::vector<OmniRecord> records;
  records.reserve(records_to_reserve(path, kHroRecordLength, 527040));  // a leap year of minutes
  for_each_line(path, "read_omni_hro_file", [&](std::string_view line, long line_number) {
    if (is_blank(line)) return;
    // Trailing blanks after the 299 characters are tolerated, anything else is not.
    if (line.size() < static_cast<std::size_t>(kHroRecordLength) ||
        !is_blank(line.substr(kHroRecordLength))) {
      fail(path, line_number,
           "an OMNI HRO 1-min record has " + std::to_string(kHroRecordLength) +
               " characters (46 fixed-width fields), this line has " + std::to_string(line.size()));
    }
    for (int column = 0; column < kHroRecordLength; ++column) {
      const char c = line[column];
      if (!((c >= '0' && c <= '9') || c == ' ' || c == '.' || c == '-' || c == '+' || c == 'E' ||
            c == 'e')) {
        fail(path, line_number,
             std::string("unexpected character '") + c + "' at column " +
                 std::to_string(column + 1) + " (only numbers and blanks belong in a record)");
      }
    }
    const int year = hro_field<int>(line, kYear, path, line_number);
    const int doy = hro_field<int>(line, kDoy, path, line_number);
    const int hour = hro_field<int>(line, kHour, path, line_number);
    const int minute = hro_field<int>(line, kMinute, path, line_number);
    if (year < 1963 || year > 2200)
      fail(path, line_number, "year " + std::to_string(year) + " out of range");
    if (doy < 1 || doy > days_in_year(year)) {
      fail(path, line_number,
           "day of year " + std::to_string(doy) + " does not exist in " + std::to_string(year));
    }
    if (hour < 0 || hour > 23)
      fail(path, line_number, "hour " + std::to_string(hour) + " not in 0..23");
    if (minute < 0 || minute > 59) {
      fail(path, line_number, "minute " + std::to_string(minute) + " not in 0..59");
    }
    const double speed = hro_field<double>(line, kSpeed, path, line_number);
    const double vx = hro_field<double>(line, kVx, path, line_number);
    const double vy = hro_field<double>(line, kVy, path, line_number);
    const double vz = hro_field<double>(line, kVz, path, line_number);
    const double density = hro_field<double>(line, kDensity, path, line_number);

    OmniRecord record;
    record.unix_minute = unix_minute_from_doy(year, doy, hour, minute);
    // Fill values: 99999.9 (F8.1 fields), 999.99 (F7.2 density).
    record.speed_m_s = speed >= 99999.0 ? kNaN : speed * kKm;
    const bool vector_missing =
        std::fabs(vx) >= 99999.0 || std::fabs(vy) >= 99999.0 || std::fabs(vz) >= 99999.0;
    record.vx_gse_m_s = vector_missing ? kNaN : vx * kKm;
    record.vy_gse_m_s = vector_missing ? kNaN : vy * kKm;
    record.vz_gse_m_s = vector_missing ? kNaN : vz * kKm;
    record.density_m3 = density >= 999.98 ? kNaN : density * kPerCm3;
    records.push_back(record);
  });
  return records;
}

// --- CSV ----------------------------------------------------------------------------------------

namespace {

// Splits a CSV line at commas (no quoting: OMNI exports hold only numbers and time stamps).
void split_csv(std::string_view line, std::vector<std::string_view>& fields) {
  fields.clear();
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = line.find(',', begin);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(begin)));
      return;
    }
    fields.push_back(trim(line.substr(begin, comma - begin)));
    begin = comma + 1;
  }
}

std::string lower(std::string_view text) {
  std::string out(text);
  for (char& c : out) {
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  }
  return out;
}

// "YYYY-MM-DD HH:MM[:SS]" (or with 'T') -> unix minute; false if malformed or not a whole minute.
bool parse_timestamp(std::string_view text, std::int64_t& unix_minute) {
  if (text.size() != 16 && text.size() != 19) return false;
  if (text[4] != '-' || text[7] != '-' || (text[10] != ' ' && text[10] != 'T') || text[13] != ':') {
    return false;
  }
  int year = 0, month = 0, day = 0, hour = 0, minute = 0, second = 0;
  if (!parse_number(text.substr(0, 4), year) || !parse_number(text.substr(5, 2), month) ||
      !parse_number(text.substr(8, 2), day) || !parse_number(text.substr(11, 2), hour) ||
      !parse_number(text.substr(14, 2), minute)) {
    return false;
  }
  if (text.size() == 19 && (text[16] != ':' || !parse_number(text.substr(17, 2), second))) {
    return false;
  }
  static constexpr int kMonthDays[] = {31, 29, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  if (month < 1 || month > 12 || day < 1 || day > kMonthDays[month - 1] ||
      (month == 2 && day == 29 && !is_leap_year(year)) || hour > 23 || minute > 59 || second != 0) {
    return false;
  }
  unix_minute =
      days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day)) * 1440 +
      hour * 60 + minute;
  return true;
}

}  // namespace

std::vector<OmniRecord> read_omni_csv_file(const std::string& path) {
  std::vector<OmniRecord> records;
  // A month of minutes; a record line has at least 20 characters ("YYYY-MM-DD HH:MM,S,N").
  records.reserve(records_to_reserve(path, 20, 44640));
  std::vector<std::string_view> fields;
  std::size_t column_count = 0;
  int col_time = -1, col_speed = -1, col_density = -1, col_vx = -1, col_vy = -1, col_vz = -1;
  bool have_header = false;

  for_each_line(path, "read_omni_csv_file", [&](std::string_view line, long line_number) {
    if (is_blank(line)) return;
    split_csv(line, fields);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        const std::string name = lower(fields[i]);
        const int index = static_cast<int>(i);
        if (name == "timestamp") col_time = index;
        if (name == "speed") col_speed = index;
        if (name == "proton_density") col_density = index;
        if (name == "vx_gse") col_vx = index;
        if (name == "vy_gse") col_vy = index;
        if (name == "vz_gse") col_vz = index;
      }
      if (col_time < 0 || col_speed < 0 || col_density < 0) {
        fail(path, line_number,
             "the header must name the columns timestamp, speed and proton_density, got '" +
                 std::string(line) + "'");
      }
      if ((col_vx < 0) != (col_vy < 0) || (col_vx < 0) != (col_vz < 0)) {
        fail(path, line_number, "the header names only some of vx_gse, vy_gse, vz_gse");
      }
      column_count = fields.size();
      have_header = true;
      return;
    }
    if (fields.size() != column_count) {
      fail(path, line_number,
           "expected " + std::to_string(column_count) +
               " comma-separated fields (as the header), got " + std::to_string(fields.size()));
    }
    OmniRecord record;
    if (!parse_timestamp(fields[col_time], record.unix_minute)) {
      fail(path, line_number,
           "timestamp '" + std::string(fields[col_time]) +
               "' is not a valid 'YYYY-MM-DD HH:MM[:00]' on a whole minute");
    }
    // Empty = missing; a number is read; anything else is an error naming the column.
    auto value = [&](int column, const char* name, double fill_threshold) {
      if (column < 0) return kNaN;
      const std::string_view text = fields[column];
      if (text.empty()) return kNaN;
      double v = 0.0;
      if (!parse_number(text, v) || !std::isfinite(v)) {
        fail(path, line_number,
             std::string("column ") + name + " is not a number: '" + std::string(text) + "'");
      }
      return std::fabs(v) >= fill_threshold ? kNaN : v;  // OMNI's all-9s fill values
    };
    const double speed = value(col_speed, "speed", 99999.0);
    const double density = value(col_density, "proton_density", 999.98);
    const double vx = value(col_vx, "vx_gse", 99999.0);
    const double vy = value(col_vy, "vy_gse", 99999.0);
    const double vz = value(col_vz, "vz_gse", 99999.0);
    record.speed_m_s = speed * kKm;
    record.density_m3 = density * kPerCm3;
    const bool vector_missing = std::isnan(vx) || std::isnan(vy) || std::isnan(vz);
    record.vx_gse_m_s = vector_missing ? kNaN : vx * kKm;
    record.vy_gse_m_s = vector_missing ? kNaN : vy * kKm;
    record.vz_gse_m_s = vector_missing ? kNaN : vz * kKm;
    records.push_back(record);
  });
  if (!have_header) {
    throw OmniFormatError(path + ":1: empty file, expected a CSV header line");
  }
  return records;
}

std::vector<OmniRecord> read_omni_file(const std::string& path) {
  auto ends_with = [&](const char* suffix) {
    const std::string s = suffix;
    return path.size() >= s.size() && lower(path.substr(path.size() - s.size())) == s;
  };
  if (ends_with(".csv")) return read_omni_csv_file(path);
  if (ends_with(".asc") || ends_with(".dat") || ends_with(".txt")) return read_omni_hro_file(path);
  throw std::invalid_argument("read_omni_file: cannot tell the format of '" + path +
                              "' (expected .asc/.dat/.txt for OMNI HRO ASCII or .csv)");
}

std::vector<OmniRecord> read_omni_files(const std::vector<std::string>& paths) {
  std::vector<OmniRecord> all;
  for (const std::string& path : paths) {
    std::vector<OmniRecord> records = read_omni_file(path);
    all.insert(all.end(), records.begin(), records.end());
  }
  return all;
}

}  // namespace ves
