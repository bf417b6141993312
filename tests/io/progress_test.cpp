// Tests of the progress reporter (sim_node/io/progress) with an injected wall clock: no sleeping.
#include "io/progress.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

using ves::io::ProgressReporter;

namespace {
std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}
}  // namespace

TEST(Progress, PrintsAtMostOncePerIntervalWithSpeedAndEta) {
  double wall = 100.0;  // arbitrary origin
  std::ostringstream out;
  ProgressReporter p(10.0, 36000.0, out, [&] { return wall; });
  // 1000 simulated seconds per wall second, updates every 0.5 wall s.
  int printed = 0;
  for (int i = 1; i <= 60; ++i) {
    wall = 100.0 + 0.5 * i;
    if (p.update(500.0 * i)) ++printed;
  }
  EXPECT_EQ(printed, 3);  // at wall 10, 20, 30 s after the start
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 3u);
  // First line: t = 10000 s (2:46:40) of 10:00:00, 27.8 %, 1000x, ETA (36000-10000)/1000 s.
  EXPECT_EQ(lines[0],
            "t = 10000.0 s (2:46:40) of 10:00:00, 27.8% | 1000x real time (avg 1000x) | "
            "ETA 0:00:26");
  EXPECT_NE(lines[2].find("ETA 0:00:06"), std::string::npos) << lines[2];
}

TEST(Progress, RecentAndAverageSpeedsDiffer) {
  double wall = 0.0;
  std::ostringstream out;
  ProgressReporter p(1.0, -1.0, out, [&] { return wall; });
  wall = 1.0;
  EXPECT_TRUE(p.update(100.0));  // 100x
  wall = 2.0;
  EXPECT_TRUE(p.update(400.0));  // 300x over the last second, 200x on average
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_NE(lines[1].find("300x real time (avg 200x)"), std::string::npos) << lines[1];
  // No tmax: neither percentage nor ETA.
  EXPECT_EQ(lines[1].find("ETA"), std::string::npos);
  EXPECT_EQ(lines[1].find("%"), std::string::npos);
}

TEST(Progress, DisabledPrintsNothingAndBadIntervalIsAnError) {
  double wall = 0.0;
  std::ostringstream out;
  ProgressReporter p(0.0, 100.0, out, [&] { return wall; });
  for (int i = 0; i < 100; ++i) {
    wall += 1000.0;
    EXPECT_FALSE(p.update(i));
  }
  p.finish(100.0);
  EXPECT_TRUE(out.str().empty());
  EXPECT_THROW(ProgressReporter(-1.0, 0.0, out), std::invalid_argument);
  EXPECT_THROW(ProgressReporter(std::nan(""), 0.0, out), std::invalid_argument);
}

TEST(Progress, FinishAndRestartedRunUseTheStartTime) {
  double wall = 50.0;
  std::ostringstream out;
  // A run restored at t = 5000 s: speed counts only what this run simulated.
  ProgressReporter p(
      5.0, 10000.0, out, [&] { return wall; }, 5000.0);
  wall = 60.0;
  EXPECT_TRUE(p.update(6000.0));
  EXPECT_NE(out.str().find("100x real time (avg 100x) | ETA 0:00:40"), std::string::npos)
      << out.str();
  wall = 100.0;
  p.finish(10000.0);
  EXPECT_NE(out.str().find("done: t = 10000.0 s (2:46:40) in 0:00:50 wall, 100x real time"),
            std::string::npos)
      << out.str();
}

TEST(Progress, DurationFormat) {
  EXPECT_EQ(ProgressReporter::format_duration(0.0), "0:00:00");
  EXPECT_EQ(ProgressReporter::format_duration(3661.4), "1:01:01");
  EXPECT_EQ(ProgressReporter::format_duration(90061.0), "1d 01:01:01");
  EXPECT_EQ(ProgressReporter::format_duration(-1.0), "?");
}
