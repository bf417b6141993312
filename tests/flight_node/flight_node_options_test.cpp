// flight_node's command line (flight_node_options.hpp): the DDS options in sim_node's spelling
// (--domain_id, --partition, --dds_profile, --qos_file), the earlier spellings as aliases, and
// messages that name the option as given.
#include "flight_node_options.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace ves::flight {
namespace {

std::string error_of(const std::vector<std::string>& args) {
  try {
    parse_flight_node_options(args);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(FlightNodeOptions, DefaultsAndTheOtherOptions) {
  const FlightNodeOptions o = parse_flight_node_options({});
  EXPECT_EQ(o.dds.domain_id, 0);
  EXPECT_EQ(o.dds.partition, "vesvision");
  EXPECT_EQ(o.dds.profile, "ves_local");
  EXPECT_EQ(o.dds.qos_file, "");
  EXPECT_EQ(o.dds.node_name, "flight_node");
  EXPECT_FALSE(o.help);
  const FlightNodeOptions p = parse_flight_node_options(
      {"--algorithm", "constant_voltage", "--pacing", "realtime", "--speed", "4", "--quiet"});
  EXPECT_EQ(p.algorithm, "constant_voltage");
  EXPECT_TRUE(p.realtime);
  EXPECT_EQ(p.speed, 4.0);
  EXPECT_TRUE(p.quiet);
  EXPECT_TRUE(parse_flight_node_options({"--help"}).help);
  EXPECT_TRUE(parse_flight_node_options({"--list-algorithms"}).list_algorithms);
}

TEST(FlightNodeOptions, DdsOptionsInSimNodeSpelling) {
  const FlightNodeOptions o =
      parse_flight_node_options({"--domain_id", "17", "--partition", "run7", "--dds_profile",
                                 "ves_udp", "--qos_file", "my_qos.xml"});
  EXPECT_EQ(o.dds.domain_id, 17);
  EXPECT_EQ(o.dds.partition, "run7");
  EXPECT_EQ(o.dds.profile, "ves_udp");
  EXPECT_EQ(o.dds.qos_file, "my_qos.xml");
}

TEST(FlightNodeOptions, EarlierSpellingsAreAliases) {
  const FlightNodeOptions o = parse_flight_node_options(
      {"--domain", "18", "--profile", "ves_shm", "--qos-file", "other.xml"});
  EXPECT_EQ(o.dds.domain_id, 18);
  EXPECT_EQ(o.dds.profile, "ves_shm");
  EXPECT_EQ(o.dds.qos_file, "other.xml");
  // The last one given wins, whatever its spelling.
  EXPECT_EQ(parse_flight_node_options({"--domain", "3", "--domain_id", "4"}).dds.domain_id, 4);
}

TEST(FlightNodeOptions, ErrorsNameTheSpellingGiven) {
  EXPECT_EQ(error_of({"--domain", "300"}), "option --domain: '300' is not an integer in 0..232");
  EXPECT_EQ(error_of({"--domain_id", "1.5"}),
            "option --domain_id: '1.5' is not an integer in 0..232");
  EXPECT_EQ(error_of({"--profile", ""}), "option --profile: '' must not be empty");
  EXPECT_EQ(error_of({"--qos-file"}), "option --qos-file needs a value (see --help)");
  EXPECT_EQ(error_of({"--speed", "0"}), "option --speed: must be positive");
  EXPECT_EQ(error_of({"--domian", "3"}), "unknown option '--domian' (see --help)");
}

TEST(FlightNodeOptions, UsageDocumentsTheSimNodeSpellingAndTheAliases) {
  const std::string usage = flight_node_usage();
  for (const char* text :
       {"--domain_id N", "(also --domain)", "--dds_profile NAME", "(also --profile)",
        "--qos_file FILE", "(also --qos-file)", "--partition NAME"}) {
    EXPECT_NE(usage.find(text), std::string::npos) << text;
  }
}

TEST(FlightNodeOptions, AlgorithmParameters) {
  const FlightNodeOptions o = parse_flight_node_options(
      {"--param", "sail_angle_deg=30", "--param", "spin_period_s=2400,gain=2"});
  ASSERT_EQ(o.parameters.size(), 3u);
  EXPECT_EQ(o.parameters.at("sail_angle_deg"), 30.0);
  EXPECT_EQ(o.parameters.at("spin_period_s"), 2400.0);
  EXPECT_TRUE(parse_flight_node_options({}).parameters.empty());
  EXPECT_NE(error_of({"--param", "sail_angle_deg"})
                .find("option --param: algorithm parameter 'sail_angle_deg': expected NAME=VALUE"),
            std::string::npos);
}

}  // namespace
}  // namespace ves::flight
