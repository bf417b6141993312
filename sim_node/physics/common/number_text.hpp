// Doubles as text, the two ways vesvision writes them:
//   exact_number_text(x)          the shortest text that reads back to the same double
//                                 (std::to_chars): options, event scripts, time series;
//   significant_digits_text(x, n) printf's "%.<n>g": n = 17 also reads back exactly but shows
//                                 the binary value's digits (0.10000000000000001); smaller n
//                                 for short messages.
// Both are locale-independent. Texts already written to files keep their format: every caller
// uses the function that produces exactly the text it produced before.
#pragma once

#include <charconv>
#include <cstdio>
#include <string>

namespace ves {

// Shortest round-trip text: "0.1", "20000", "1e-07", "inf", "-inf", "nan" or "-nan".
inline std::string exact_number_text(double x) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, result.ptr);
}

// printf("%.<digits>g", x); digits is clamped to 1..17.
inline std::string significant_digits_text(double x, int digits) {
  const int precision = digits < 1 ? 1 : (digits > 17 ? 17 : digits);
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, x);
  return buffer;
}

}  // namespace ves
