// UTC calendar arithmetic for the solar wind time axis.
//
// The solar wind series lives on a grid of whole UTC minutes counted from 1970-01-01T00:00Z
// ("unix minutes"). OMNI's time stamps are UTC without leap seconds, so simulation time
// t [s] since the start epoch maps to unix minute start_minute + t / 60 exactly; leap seconds
// are ignored (at most 27 s over the whole OMNI era, far below the data's 1-min cadence).
#pragma once

#include <cstdint>
#include <string>

namespace ves {

// Days from 1970-01-01 to the proleptic Gregorian date (year, month 1..12, day 1..31).
// Howard Hinnant's "days_from_civil" algorithm (public domain description).
constexpr std::int64_t days_from_civil(std::int64_t year, unsigned month, unsigned day) {
  year -= month <= 2 ? 1 : 0;
  const std::int64_t era = (year >= 0 ? year : year - 399) / 400;
  const unsigned year_of_era = static_cast<unsigned>(year - era * 400);                   // [0,399]
  const unsigned day_of_year = (153 * (month + (month > 2 ? -3 : 9)) + 2) / 5 + day - 1;  // [0,365]
  const unsigned day_of_era = year_of_era * 365 + year_of_era / 4 - year_of_era / 100 + day_of_year;
  return era * 146097 + static_cast<std::int64_t>(day_of_era) - 719468;
}

constexpr bool is_leap_year(std::int64_t year) {
  return (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
}

constexpr int days_in_year(std::int64_t year) {
  return is_leap_year(year) ? 366 : 365;
}

// Unix minute of the start of (year, day of year 1..366, hour, minute).
constexpr std::int64_t unix_minute_from_doy(std::int64_t year, int day_of_year, int hour,
                                            int minute) {
  return (days_from_civil(year, 1, 1) + day_of_year - 1) * 1440 + hour * 60 + minute;
}

// Calendar fields of a unix minute.
struct UtcMinute {
  std::int64_t year = 1970;
  int month = 1;        // 1..12
  int day = 1;          // 1..31
  int day_of_year = 1;  // 1..366
  int hour = 0;         // 0..23
  int minute = 0;       // 0..59
};

UtcMinute utc_from_unix_minute(std::int64_t unix_minute);

// "YYYY-MM-DD HH:MM" of a unix minute (for messages and the viewer).
std::string format_unix_minute(std::int64_t unix_minute);

// The seed's options yyyymmdd (e.g. 20000101) and hhmm (e.g. 0 or 1230) as a unix minute.
// Throws std::invalid_argument naming the bad value if the date or time does not exist.
std::int64_t solar_wind_start_minute(long yyyymmdd, long hhmm);

}  // namespace ves
