// The campaign file format (campaign/campaign_file.hpp): sections, settings, axes, draws and
// every error with its FILE:LINE and nearest-name suggestion.
#include "campaign_file.hpp"

#include <gtest/gtest.h>

#include <string>

namespace ves::campaign {
namespace {

// The message of the CampaignFileError that parsing TEXT throws ("" if none).
std::string error_of(const std::string& text) {
  try {
    parse_campaign_text(text, "/tmp/c/x.campaign");
  } catch (const CampaignFileError& e) {
    return e.what();
  }
  return "";
}

TEST(file, ReadsEverySection) {
  const CampaignFile c = parse_campaign_text(
      "# comment\n[campaign]\nname = s1\nworkers = 3\ndomain_ids = 135-140\nflight = lockstep\n"
      "keep = csv, nc\nsummary = final_delta_v, slack_events\n"
      "[base]\nNw = 4\neventfile = faults/a.ves   # relative to the file\n"
      "[vary]\nseed = 1, 2, 3\nsensor_noise = grid 0 0.02 3\nyyyymmdd = dates 20200101 20200122 7\n"
      "[random]\ndraws = 5\nseed = 9\nvSW = uniform 3e5 5e5\n",
      "/tmp/c/x.campaign");
  EXPECT_EQ(c.name, "s1");
  EXPECT_EQ(c.output_dir, "/tmp/c/s1");
  EXPECT_EQ(c.workers, 3);
  EXPECT_EQ(c.first_domain_id, 135);
  EXPECT_EQ(c.last_domain_id, 140);
  EXPECT_EQ(c.flight, FlightPlacement::kLockstep);
  EXPECT_EQ(c.keep, (std::vector<std::string>{"csv", "nc"}));
  EXPECT_EQ(c.summary, (std::vector<std::string>{"final_delta_v", "slack_events"}));
  ASSERT_EQ(c.base.size(), 2u);
  EXPECT_EQ(c.base[1].value, "/tmp/c/faults/a.ves");
  EXPECT_EQ(c.base[1].origin, "/tmp/c/x.campaign:11");
  ASSERT_EQ(c.axes.size(), 3u);
  EXPECT_EQ(c.axes[0].values, (std::vector<std::string>{"1", "2", "3"}));
  EXPECT_EQ(c.axes[1].values, (std::vector<std::string>{"0", "0.01", "0.02"}));
  EXPECT_EQ(c.axes[2].values,
            (std::vector<std::string>{"20200101", "20200108", "20200115", "20200122"}));
  EXPECT_EQ(c.draws, 5);
  EXPECT_EQ(c.random_seed, 9u);
  ASSERT_EQ(c.dispersions.size(), 1u);
  EXPECT_EQ(c.dispersions[0].option, "vSW");
}

TEST(file, DateAxisCrossesMonthsAndLeapDays) {
  const CampaignFile c =
      parse_campaign_text("[vary]\nyyyymmdd = dates 20200226 20200302 2\n", "/tmp/x.campaign");
  EXPECT_EQ(c.axes[0].values, (std::vector<std::string>{"20200226", "20200228", "20200301"}));
  const CampaignFile y =
      parse_campaign_text("[vary]\nyyyymmdd = dates 20191225 20200108 7\n", "/tmp/x.campaign");
  EXPECT_EQ(y.axes[0].values, (std::vector<std::string>{"20191225", "20200101", "20200108"}));
}

TEST(file, QuotedListItemsKeepCommasAndEmptyValues) {
  const CampaignFile c =
      parse_campaign_text("[vary]\neventfile = \"a,b.ves\", \"\"\n", "/tmp/x.campaign");
  EXPECT_EQ(c.axes[0].values, (std::vector<std::string>{"/tmp/a,b.ves", ""}));
}

TEST(file, ErrorsNameTheLineAndTheNearestName) {
  EXPECT_EQ(error_of("[campaign]\n\n[vray]\n"),
            "/tmp/c/x.campaign:3: unknown section [vray]; did you mean 'vary'? (sections: "
            "[campaign] [base] [vary] [random])");
  EXPECT_NE(error_of("[base]\nNww = 4\n")
                .find("x.campaign:2: unknown sim_node option 'Nww'; did "
                      "you mean 'Nw'?"),
            std::string::npos);
  EXPECT_NE(error_of("[campaign]\nworker = 2\n")
                .find("x.campaign:2: unknown [campaign] setting 'worker'; did you mean 'workers'?"),
            std::string::npos);
  EXPECT_NE(error_of("[campaign]\nsummary = final_deltav\n")
                .find("unknown quantity 'final_deltav'; did you mean 'final_delta_v'?"),
            std::string::npos);
  EXPECT_NE(error_of("[campaign]\nkeep = cvs\n").find("did you mean 'csv'?"), std::string::npos);
  EXPECT_NE(error_of("[campaign]\nflight = lockstpe\n").find("did you mean 'lockstep'?"),
            std::string::npos);
  EXPECT_NE(error_of("Nw = 4\n").find("x.campaign:1: 'Nw' is outside a section"),
            std::string::npos);
  EXPECT_NE(error_of("[base]\nNw 4\n").find("x.campaign:2: expected 'name = value'"),
            std::string::npos);
}

TEST(file, BaseValuesAreCheckedBySimNodesRegistry) {
  const std::string e = error_of("[base]\ntmax = 10\ndt_output = -1\n");
  EXPECT_NE(e.find("dt_output"), std::string::npos) << e;
  EXPECT_NE(e.find("x.campaign:3"), std::string::npos) << e;
  EXPECT_NE(error_of("[base]\nyyyymmdd = 20010229\n").find("not a valid date"), std::string::npos);
}

TEST(file, RefusesWhatTheCampaignSetsAndDoubleDefinitions) {
  EXPECT_NE(error_of("[base]\noutput = x\n").find("option output is set by the campaign"),
            std::string::npos);
  EXPECT_NE(error_of("[vary]\ndomain_id = 1, 2\n").find("set by the campaign"), std::string::npos);
  EXPECT_NE(error_of("[base]\nseed = 1\n[vary]\nseed = 1, 2\n")
                .find("x.campaign:4: seed is varied here and also set in [base] at "
                      "/tmp/c/x.campaign:2"),
            std::string::npos);
  EXPECT_NE(error_of("[base]\nNw = 4\nNw = 5\n").find("x.campaign:3: [base] Nw is given twice"),
            std::string::npos);
}

TEST(file, AxisAndDrawSyntax) {
  EXPECT_NE(error_of("[vary]\nsensor_noise = grid 0 1\n").find("expected 'grid FROM TO COUNT'"),
            std::string::npos);
  EXPECT_NE(error_of("[vary]\nNw = grid 1 4 3\n").find("not a whole number"), std::string::npos);
  EXPECT_NE(error_of("[vary]\nyyyymmdd = dates 20200101 20200230 7\n").find("not a date"),
            std::string::npos);
  EXPECT_NE(error_of("[random]\nvSW = unifrom 1 2\n").find("did you mean 'uniform'?"),
            std::string::npos);
  EXPECT_NE(error_of("[random]\nNw = uniform 1 4\n").find("only real-valued"), std::string::npos);
  EXPECT_NE(error_of("[random]\nvSW = uniform 2 1\n").find("LOW < HIGH"), std::string::npos);
  EXPECT_NE(error_of("[campaign]\ndomain_ids = 200-300\n").find("within 0-232"), std::string::npos);
}

}  // namespace
}  // namespace ves::campaign
