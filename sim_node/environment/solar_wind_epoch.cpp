// UTC calendar helpers (see solar_wind_epoch.hpp).
#include "environment/solar_wind_epoch.hpp"

#include <cstdio>
#include <stdexcept>

namespace ves {

UtcMinute utc_from_unix_minute(std::int64_t unix_minute) {
  // Floor division so that minutes before 1970 map correctly too.
  std::int64_t days = unix_minute >= 0 ? unix_minute / 1440 : -((-unix_minute + 1439) / 1440);
  const std::int64_t minute_of_day = unix_minute - days * 1440;
  // Inverse of days_from_civil (Hinnant's civil_from_days).
  days += 719468;
  const std::int64_t era = (days >= 0 ? days : days - 146096) / 146097;
  const unsigned day_of_era = static_cast<unsigned>(days - era * 146097);
  const unsigned year_of_era =
      (day_of_era - day_of_era / 1460 + day_of_era / 36524 - day_of_era / 146096) / 365;
  const unsigned day_of_march_year =
      day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
  const unsigned mp = (5 * day_of_march_year + 2) / 153;
  const unsigned day = day_of_march_year - (153 * mp + 2) / 5 + 1;
  const unsigned month = mp < 10 ? mp + 3 : mp - 9;
  const std::int64_t year =
      static_cast<std::int64_t>(year_of_era) + era * 400 + (month <= 2 ? 1 : 0);

  UtcMinute utc;
  utc.year = year;
  utc.month = static_cast<int>(month);
  utc.day = static_cast<int>(day);
  utc.day_of_year = static_cast<int>(days - 719468 - days_from_civil(year, 1, 1)) + 1;
  utc.hour = static_cast<int>(minute_of_day / 60);
  utc.minute = static_cast<int>(minute_of_day % 60);
  return utc;
}

std::string format_unix_minute(std::int64_t unix_minute) {
  const UtcMinute utc = utc_from_unix_minute(unix_minute);
  char text[40];
  std::snprintf(text, sizeof text, "%04lld-%02d-%02d %02d:%02d", static_cast<long long>(utc.year),
                utc.month, utc.day, utc.hour, utc.minute);
  return text;
}

std::int64_t solar_wind_start_minute(long yyyymmdd, long hhmm) {
  const long year = yyyymmdd / 10000;
  const long month = (yyyymmdd / 100) % 100;
  const long day = yyyymmdd % 100;
  static constexpr int kMonthDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool date_ok = yyyymmdd >= 10000101 && yyyymmdd <= 99991231 && month >= 1 && month <= 12 &&
                       day >= 1 &&
                       day <= kMonthDays[month >= 1 && month <= 12 ? month - 1 : 0] +
                                  (month == 2 && is_leap_year(year) ? 1 : 0);
  if (!date_ok) {
    throw std::invalid_argument("solar_wind_start_minute: yyyymmdd = " + std::to_string(yyyymmdd) +
                                " is not a calendar date YYYYMMDD (e.g. 20000101)");
  }
  if (hhmm < 0 || hhmm / 100 > 23 || hhmm % 100 > 59) {
    throw std::invalid_argument("solar_wind_start_minute: hhmm = " + std::to_string(hhmm) +
                                " is not a time of day HHMM (0000..2359)");
  }
  return days_from_civil(year, static_cast<unsigned>(month), static_cast<unsigned>(day)) * 1440 +
         (hhmm / 100) * 60 + hhmm % 100;
}

}  // namespace ves
