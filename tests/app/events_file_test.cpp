// StringSimulation in-process: event scripts reach the sensors (tether0_cut, requests), scripted
// commands are clamped to the hardware limits and every event is written to OUTPUT.events.csv
// with its source file:line.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app_test_util.hpp"

namespace ves::app {
namespace {

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    out.push_back(text.substr(start, nl - start));
  return out;
}

TEST(EventsFile, CutTetherRequestsAndClampedCommands) {
  const auto dir = test::temp_dir("events");
  const std::string script = (dir / "run.ves").string();
  test::write_file(script,
                   "t=100 cut_tether 0\n"
                   "t=150 request damping on\n"
                   "t=200 reel_speed 2 5.0 10\n"
                   "t=250 message \"a, quoted \\\"text\\\"\"\n");
  const std::string base = (dir / "run").string();
  bool cut_seen_at_100 = false, damping_seen = false;
  {
    StringSimulation sim(
        test::make_options({"Nw=4", "Np=6", "L0init=2000", "threads=1", "output_format=csv",
                            "output=" + base, "eventfile=" + script}));
    test::run_free(sim, "", 400.0, [&](const SensorsData& s) {
      if (s.time_s == 100.0) cut_seen_at_100 = s.tether0_cut;
      if (s.time_s >= 150.0) damping_seen = s.damping_mode_requested != 0;
      if (s.time_s < 100.0) {
        EXPECT_FALSE(s.tether0_cut);
      }
    });
    EXPECT_TRUE(sim.rig().tether_cut(0));
    EXPECT_FALSE(sim.rig().tether_cut(1));
    // The reel speed beyond reel_maxspeed (0.1 m/s) was clamped: 10 s of change then 0.1 m/s.
    EXPECT_NEAR(sim.rig().get_tether_outlet_length(2), 2000.0 + 0.1 * (400 - 200 - 5), 2.0);
    EXPECT_EQ(sim.events_path(), base + ".events.csv");
    sim.finish();
  }
  EXPECT_TRUE(cut_seen_at_100);  // the algorithm sees the cut at the tick of the event
  EXPECT_TRUE(damping_seen);

  const std::vector<std::string> lines = lines_of(test::read_file(base + ".events.csv"));
  ASSERT_GE(lines.size(), 8u);
  EXPECT_EQ(lines[0], "time_s,kind,text,source");
  EXPECT_EQ(lines[1], "100,script,cut_tether 0," + script + ":1");
  EXPECT_EQ(lines[2], "100,tether_cut,tether 0 cut at its root," + script + ":1");
  // cut_tether W is the fault tether_cut W 0 (docs/faults.md).
  EXPECT_EQ(lines[3], "100,fault_start,tether_cut W=0 S=0 m (permanent)," + script + ":1");
  EXPECT_EQ(lines[4], "150,script,request damping on," + script + ":2");
  EXPECT_EQ(lines[5], "200,script,reel_speed 2 5 10," + script + ":3");
  EXPECT_EQ(lines[6], "200,clamped,reel_speed 2 5 10: clamped or rejected by the hardware limits," +
                          script + ":3");
  // RFC 4180 quoting of a text with a comma and quotes.
  EXPECT_NE(lines[7].find("250,script,\"message \"\"a, quoted"), std::string::npos) << lines[7];
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ves::app
