// Command line of flight_node (docs/flight_api.md "Running flight_node"). Pure parsing: bad
// input -> std::invalid_argument naming the option as given, the value and why.
#pragma once

#include <string>
#include <vector>

#include "algorithm_parameters.hpp"
#include "dds_node.hpp"

namespace ves::flight {

struct FlightNodeOptions {
  bool help = false;             // --help: print flight_node_usage() and exit
  bool list_algorithms = false;  // --list-algorithms: print the built-in names and exit
  dds::DdsConfig dds;            // --domain_id, --partition, --dds_profile, --qos_file, --security
  std::string algorithm = "spin_control";
  AlgorithmParameters parameters;  // --param NAME=VALUE (repeatable)
  bool realtime = false;
  double speed = 1.0;            // realtime: sim seconds per wall second
  bool exit_on_sim_lost = true;  // else wait for a new sim
  double wait_timeout_s = -1;    // [s] < 0: wait for a sim forever
  bool quiet = false;
};

// Parses argv[1..argc-1]. Throws std::invalid_argument("option --speed: must be positive").
FlightNodeOptions parse_flight_node_options(const std::vector<std::string>& args);
std::string flight_node_usage();

}  // namespace ves::flight
