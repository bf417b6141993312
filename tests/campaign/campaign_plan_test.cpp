// The runs of a plan (campaign/campaign_plan.hpp): combinations, draws, DDS assignments,
// sim_node's checks of each run and the command that repeats a run.
#include "campaign_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

namespace ves::campaign {
namespace {

Plan plan_of(const std::string& text, const std::string& path = "/tmp/p/x.campaign") {
  return make_plan(parse_campaign_text(text, path), {"/bin/sim_node", "/bin/flight_node"});
}

TEST(plan, SixteenRunsFirstAxisSlowest) {
  const Plan p = plan_of(
      "[campaign]\ndomain_ids = 135-140\npartition = t_42\n[base]\nNw = 4\n[vary]\n"
      "yyyymmdd = dates 20200101 20200122 7\neventfile = \"\", \"\"\nseed = 1, 2\n");
  ASSERT_EQ(p.runs.size(), 16u);
  EXPECT_EQ(p.parameter_names, (std::vector<std::string>{"yyyymmdd", "eventfile", "seed"}));
  EXPECT_EQ(p.runs[0].parameters[0].second, "20200101");
  EXPECT_EQ(p.runs[1].parameters[2].second, "2");
  EXPECT_EQ(p.runs[4].parameters[0].second, "20200108");
  EXPECT_EQ(p.runs[15].parameters[0].second, "20200122");
  std::set<std::string> partitions;
  for (const PlannedRun& r : p.runs) {
    EXPECT_EQ(r.invalid_reason, "") << r.id;
    EXPECT_GE(r.domain_id, 135);
    EXPECT_LE(r.domain_id, 140);
    partitions.insert(r.partition);
  }
  EXPECT_EQ(partitions.size(), 16u);
  EXPECT_EQ(p.runs[7].partition, "t_42_7");
  EXPECT_EQ(p.runs[6].domain_id, 135);  // 135 + 6 mod 6
}

TEST(plan, ARunWithABadValueIsRefusedWithSimNodesMessage) {
  const Plan p = plan_of("[vary]\ndt_output = 10, -5\n");
  ASSERT_EQ(p.runs.size(), 2u);
  EXPECT_EQ(p.runs[0].invalid_reason, "");
  EXPECT_NE(p.runs[1].invalid_reason.find("dt_output"), std::string::npos);
  EXPECT_NE(p.runs[1].invalid_reason.find("x.campaign:2"), std::string::npos);
  EXPECT_NE(plan_text(p).find("REFUSED: "), std::string::npos);
}

TEST(plan, CombinationsAndEventScriptsAreCheckedToo) {
  const Plan p = plan_of("[vary]\nreel_stored_init = 1000, 30000\n");
  EXPECT_EQ(p.runs[0].invalid_reason, "");
  EXPECT_NE(p.runs[1].invalid_reason.find("reel_capacity"), std::string::npos)
      << p.runs[1].invalid_reason;
  const auto dir = std::filesystem::temp_directory_path() / "campaign_plan_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "cut9.ves") << "t=10 cut_tether 9\n";
  const Plan q = plan_of("[base]\nNw = 4\n[vary]\neventfile = cut9.ves, \"\"\n",
                         (dir / "x.campaign").string());
  EXPECT_NE(q.runs[0].invalid_reason.find("cut9.ves:1"), std::string::npos)
      << q.runs[0].invalid_reason;
  EXPECT_EQ(q.runs[1].invalid_reason, "");
}

TEST(plan, DrawsAreReproducibleAndFollowTheirDistribution) {
  const std::string text =
      "[random]\ndraws = 400\nseed = 7\nspinperiod = uniform 0.5 0.75\nsensor_noise = normal 0.01 "
      "0.002\n";
  const Plan a = plan_of(text), b = plan_of(text);
  ASSERT_EQ(a.runs.size(), 400u);
  double sum = 0, sum2 = 0;
  for (std::size_t i = 0; i < a.runs.size(); ++i) {
    EXPECT_EQ(a.runs[i].parameters, b.runs[i].parameters);
    const double period = std::atof(a.runs[i].parameters[0].second.c_str());
    EXPECT_GT(period, 0.5);
    EXPECT_LT(period, 0.75);
    const double n = std::atof(a.runs[i].parameters[1].second.c_str());
    sum += n;
    sum2 += n * n;
  }
  const double mean = sum / 400, sd = std::sqrt(sum2 / 400 - mean * mean);
  // 400 draws: the mean is within 4 standard errors (0.0004), the SD within 15 %.
  EXPECT_NEAR(mean, 0.01, 4 * 0.002 / 20);
  EXPECT_NEAR(sd, 0.002, 0.0003);
  EXPECT_EQ(a.runs[3].parameters[2], (NamedValue{"draw", "3"}));
  EXPECT_NE(
      plan_of("[random]\ndraws = 2\nseed = 8\nspinperiod = uniform 0.5 0.75\n").runs[0].parameters,
      a.runs[0].parameters);
}

TEST(plan, CommandsRepeatTheRun) {
  const Plan p = plan_of("[campaign]\nname = c\n[base]\nNw = 4\n[vary]\nseed = 3\n");
  EXPECT_EQ(run_folder(p, 3), "/tmp/p/c/runs/0003");
  EXPECT_EQ(run_command_text(p, p.runs[0]),
            "cd /tmp/p/c/runs/0000 && /bin/sim_node --output=run --domain_id=100 "
            "--partition=vescampaign_c_0 --pacing=free --algorithm=spin_control --Nw=4 --seed=3");
  const Plan l = plan_of("[campaign]\nname = c\nflight = lockstep\n");
  EXPECT_NE(run_command_text(l, l.runs[0])
                .find("/bin/flight_node --algorithm spin_control --domain_id 100 --partition "
                      "vescampaign_c_0 --wait-timeout 120 --quiet & /bin/sim_node --output=run "
                      "--domain_id=100 --partition=vescampaign_c_0 --pacing=lockstep"),
            std::string::npos);
  EXPECT_EQ(
      sim_node_arguments(p, p.runs[0], true),
      (std::vector<std::string>{"/bin/sim_node", "--restore=run.checkpoint.nc", "--domain_id=100",
                                "--partition=vescampaign_c_0", "--pacing=free"}));
}

}  // namespace
}  // namespace ves::campaign
