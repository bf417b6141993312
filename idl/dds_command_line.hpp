// The DDS options of the vesvision programs on their command lines. All three programs spell
// them as sim_node's option registry does (docs/cosimulation.md "DDS options"):
//   --domain_id N   --partition NAME   --dds_profile NAME   --qos_file FILE   --security DIR
// and accept the earlier flight_node / viewer_node spellings --domain, --profile and --qos-file
// as aliases. sim_node reads them through its registry (io/options.cpp, where the same aliases
// are registered); flight_node and viewer_node use take_dds_option() below.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "dds_node.hpp"

namespace ves::dds {

// One DDS option: its documented name and its alias (without the leading "--").
struct DdsOptionSpelling {
  const char* name;
  const char* alias;  // "" when there is none
};
// domain_id, partition, dds_profile, qos_file, security, in this order.
const std::vector<DdsOptionSpelling>& dds_option_spellings();

// If args[i] is a DDS option in either spelling ("--domain_id 3", "--domain 3"), stores its
// value (args[i + 1]) in `config`, moves i to the value and returns true; returns false for
// any other argument. Throws std::invalid_argument for a missing or bad value, naming the
// spelling given: "--domain: '300' is not an integer in 0..232".
bool take_dds_option(const std::vector<std::string>& args, std::size_t& i, DdsConfig& config);

// The usage lines of the four options, for a program's --help (defaults from DdsConfig).
std::string dds_options_usage();

}  // namespace ves::dds
