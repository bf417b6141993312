// Calendar dates YYYYMMDD as day numbers (days since 1970-01-01, proleptic Gregorian), for
// date axes of a campaign ("every 7 days from 20200101").
#pragma once

namespace ves::campaign {

long long days_from_yyyymmdd(long long yyyymmdd);
long long yyyymmdd_from_days(long long days);

}  // namespace ves::campaign
