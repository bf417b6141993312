// Summary quantities from a run's files (campaign/summary_quantities.hpp), on small files with
// known answers.
#include "summary_quantities.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "csv_fields.hpp"

namespace ves::campaign {
namespace {

namespace fs = std::filesystem;

struct RunFiles {
  std::string csv, events;
};

// Two tethers; tether 1 is cut at t = 20. Spin rate 2 pi / 100 rad/s, 2 pi / 120 after the
// cut, back to 2 pi / 100.5 from t = 40 on.
RunFiles write_run() {
  const fs::path dir = fs::temp_directory_path() / "summary_quantities_test";
  fs::create_directories(dir);
  const double w = 6.283185307179586;
  std::ofstream csv(dir / "run.csv");
  csv.precision(17);
  csv << "time [s],delta_v_x [m/s],delta_v_y [m/s],delta_v_z [m/s],spin_rate [rad/s],"
         "root_tension[0] [N],root_tension[1] [N]\n";
  csv << "0,0,0,0," << w / 100 << ",0.5,0.4\n";
  csv << "10,1,0,0," << w / 100 << ",0,0.3\n";  // tether 0 slack
  csv << "20,2,1,0," << w / 120 << ",0.6,0\n";  // tether 1 cut: not slack
  csv << "30,2,3,0," << w / 120 << ",0.7,0\n";
  csv << "40,3,4,0," << w / 100.5 << ",0.2,0\n";
  csv << "50,3,4,0," << w / 100.5 << ",0.9,0\n";
  csv << "60,3,4";  // a killed writer's last line: ignored
  std::ofstream ev(dir / "run.events.csv");
  ev << "time_s,kind,text,source\n20,tether_cut,\"tether 1 cut, at its root\",x.ves:1\n"
        "25,clamped,\"reel 0\",sim_node\n";
  return {(dir / "run.csv").string(), (dir / "run.events.csv").string()};
}

TEST(summary_quantities, KnownAnswers) {
  const RunFiles f = write_run();
  const std::vector<std::string> names = {
      "final_time",        "final_delta_v",       "min_root_tension", "max_root_tension",
      "final_spin_period", "spin_period_drift",   "slack_events",     "tether_cuts",
      "clamped_commands",  "fault_recovery_time", "mean_thrust"};
  const std::vector<double> q = compute_summary_quantities(names, f.csv, f.events, 100.0);
  EXPECT_EQ(q[0], 50);
  EXPECT_DOUBLE_EQ(q[1], 5);  // |(3, 4, 0)|
  EXPECT_EQ(q[2], 0);         // tether 0 at t = 10 (tether 1's zeros after its cut do not count)
  EXPECT_EQ(q[3], 0.9);
  EXPECT_NEAR(q[4], 100.5, 1e-9);
  EXPECT_NEAR(q[5], 0.5, 1e-9);
  EXPECT_EQ(q[6], 1);  // tether 0 once; tether 1 was cut, not slack
  EXPECT_EQ(q[7], 1);
  EXPECT_EQ(q[8], 1);
  EXPECT_NEAR(q[9], 20, 1e-12);    // cut at 20, within 1 % of 100 s from t = 40 on
  EXPECT_TRUE(std::isnan(q[10]));  // no thrust columns
}

TEST(summary_quantities, MissingFileIsAnError) {
  EXPECT_THROW(compute_summary_quantities({"final_time"}, "/nonexistent/run.csv", "", 1),
               std::runtime_error);
}

TEST(summary_quantities, CsvFieldsRoundTrip) {
  EXPECT_EQ(split_csv_line("1,\"a, \"\"b\"\"\",c\r"),
            (std::vector<std::string>{"1", "a, \"b\"", "c"}));
  EXPECT_EQ(csv_field("a,\"b\""), "\"a,\"\"b\"\"\"");
  EXPECT_EQ(csv_field("plain"), "plain");
}

}  // namespace
}  // namespace ves::campaign
