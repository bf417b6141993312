// The DDS options are spelled alike in all three programs: flight_node and viewer_node parse
// them with dds::take_dds_option() (idl/dds_command_line.hpp), sim_node through its option
// registry. This test ties the two lists together (every name and alias of the one is a
// spelling of the same option in the other) and checks that DdsConfig's defaults, which the
// other two programs use, are sim_node's registry defaults.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dds_command_line.hpp"
#include "io/options.hpp"

namespace ves {
namespace {

TEST(DdsOptionNames, SameSpellingsInSimNodeAndTheOtherPrograms) {
  const auto& spellings = dds::dds_option_spellings();
  ASSERT_EQ(spellings.size(), 5u);
  for (const dds::DdsOptionSpelling& s : spellings) {
    const io::OptionSpec* spec = io::find_option(s.name);
    ASSERT_NE(spec, nullptr) << s.name;
    EXPECT_EQ(spec->name, s.name);  // the documented spelling is sim_node's name
    if (*s.alias == '\0') {
      EXPECT_TRUE(spec->aliases.empty()) << s.name;
    } else {
      EXPECT_EQ(spec->aliases, std::vector<std::string>{s.alias}) << s.name;
    }
  }
}

TEST(DdsOptionNames, DdsConfigDefaultsAreTheRegistryDefaults) {
  const io::SimOptions sim = io::Options().values();
  const dds::DdsConfig other_programs;
  EXPECT_EQ(other_programs.domain_id, sim.domain_id);
  EXPECT_EQ(other_programs.partition, sim.partition);
  EXPECT_EQ(other_programs.profile, sim.dds_profile);
  EXPECT_EQ(other_programs.qos_file, sim.qos_file);
  EXPECT_EQ(other_programs.security_dir, sim.security);
}

TEST(DdsOptionNames, BothSpellingsParseAlike) {
  const std::vector<std::string> documented = {"--domain_id", "5",          "--dds_profile",
                                               "ves_shm",     "--qos_file", "x.xml"};
  const std::vector<std::string> aliases = {"--domain", "5",          "--profile",
                                            "ves_shm",  "--qos-file", "x.xml"};
  dds::DdsConfig a, b;
  for (std::size_t i = 0; i < documented.size(); ++i) {
    ASSERT_TRUE(dds::take_dds_option(documented, i, a)) << documented[i];
  }
  for (std::size_t i = 0; i < aliases.size(); ++i) {
    ASSERT_TRUE(dds::take_dds_option(aliases, i, b)) << aliases[i];
  }
  EXPECT_EQ(a.domain_id, 5);
  EXPECT_EQ(a.domain_id, b.domain_id);
  EXPECT_EQ(a.profile, b.profile);
  EXPECT_EQ(a.qos_file, b.qos_file);
  std::size_t i = 0;
  dds::DdsConfig c;
  EXPECT_FALSE(dds::take_dds_option({"--speed", "2"}, i, c));
  EXPECT_EQ(i, 0u);
}

}  // namespace
}  // namespace ves
