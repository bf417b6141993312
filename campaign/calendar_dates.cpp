#include "calendar_dates.hpp"

namespace ves::campaign {
namespace {

bool leap(long long y) {
  return (y % 4 == 0 && y % 100 != 0) || y % 400 == 0;
}
int month_days(long long y, int m) {
  static const int days[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  return m == 2 && leap(y) ? 29 : days[m - 1];
}
long long year_days(long long y) {
  return leap(y) ? 366 : 365;
}

}  // namespace

// Counted year by year and month by month: campaigns span a few years, so the loops are short.
long long days_from_yyyymmdd(long long yyyymmdd) {
  const long long y = yyyymmdd / 10000;
  const int m = int(yyyymmdd / 100 % 100), d = int(yyyymmdd % 100);
  long long days = 0;
  for (long long yy = 1970; yy < y; ++yy) days += year_days(yy);
  for (long long yy = y; yy < 1970; ++yy) days -= year_days(yy);
  for (int mm = 1; mm < m; ++mm) days += month_days(y, mm);
  return days + d - 1;
}

long long yyyymmdd_from_days(long long days) {
  long long y = 1970;
  while (days < 0) days += year_days(--y);
  while (days >= year_days(y)) days -= year_days(y++);
  int m = 1;
  while (days >= month_days(y, m)) days -= month_days(y, m++);
  return y * 10000 + m * 100 + (days + 1);
}

}  // namespace ves::campaign
