// Number texts (physics/common/number_text.hpp): the shortest text reads back exactly, and
// significant_digits_text is printf's %.<n>g, i.e. the same text as the ostream precision(17)
// and snprintf("%.9g") helpers it replaced (so no message or output file changes).
#include "physics/common/number_text.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <sstream>
#include <vector>

namespace ves {
namespace {

const std::vector<double> kSamples = {0.0,
                                      -0.0,
                                      0.1,
                                      1.0 / 3.0,
                                      20e3,
                                      7.2e10,
                                      -2.5e-300,
                                      4.9e-324,
                                      std::numeric_limits<double>::max(),
                                      1e21,
                                      123456789.125,
                                      std::numeric_limits<double>::infinity(),
                                      -std::numeric_limits<double>::infinity()};

TEST(NumberText, ExactTextIsShortestAndReadsBackBitwise) {
  EXPECT_EQ(exact_number_text(0.1), "0.1");
  EXPECT_EQ(exact_number_text(20e3), "20000");
  EXPECT_EQ(exact_number_text(1e-7), "1e-07");
  EXPECT_EQ(exact_number_text(-0.0), "-0");
  for (double x : kSamples) {
    if (!std::isfinite(x)) continue;
    const std::string text = exact_number_text(x);
    double back = 0;
    const auto res = std::from_chars(text.data(), text.data() + text.size(), back);
    ASSERT_EQ(res.ec, std::errc()) << text;
    EXPECT_EQ(std::memcmp(&back, &x, sizeof x), 0) << text;
  }
}

TEST(NumberText, SignificantDigitsTextIsPrintfG) {
  EXPECT_EQ(significant_digits_text(0.1, 17), "0.10000000000000001");
  EXPECT_EQ(significant_digits_text(0.1, 9), "0.1");
  EXPECT_EQ(significant_digits_text(1.0 / 3.0, 9), "0.333333333");
  EXPECT_EQ(significant_digits_text(1e21, 9), "1e+21");
  EXPECT_EQ(significant_digits_text(std::nan(""), 17), "nan");
  for (double x : kSamples) {
    std::ostringstream stream;  // the old precision(17) helpers
    stream.precision(17);
    stream << x;
    EXPECT_EQ(significant_digits_text(x, 17), stream.str());
    char buffer[64];  // the old "%.9g" helper
    std::snprintf(buffer, sizeof buffer, "%.9g", x);
    EXPECT_EQ(significant_digits_text(x, 9), buffer);
  }
}

TEST(NumberText, DigitsAreClampedToOneToSeventeen) {
  EXPECT_EQ(significant_digits_text(1.0 / 3.0, 0), "0.3");
  EXPECT_EQ(significant_digits_text(1.0 / 3.0, -5), "0.3");
  EXPECT_EQ(significant_digits_text(0.1, 40), "0.10000000000000001");
}

}  // namespace
}  // namespace ves
