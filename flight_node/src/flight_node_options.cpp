// Command line of flight_node (see flight_node_options.hpp).
#include "flight_node_options.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "dds_command_line.hpp"

namespace ves::flight {

namespace {

double number(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
    throw std::invalid_argument("option " + option + ": '" + text + "' is not a number");
  return v;
}

}  // namespace

std::string flight_node_usage() {
  return "usage: flight_node [options]\n"
         "Runs a plain-C flight algorithm (flight_node/include/vesflight.h) against sim_node.\n\n"
         "  --algorithm NAME|PATH  built-in algorithm name, or a shared library exporting\n"
         "                         flight_step() (and optionally flight_init()) [spin_control]\n"
         "  --list-algorithms      print the built-in algorithms and exit\n"
         "  --param NAME=VALUE     a number the algorithm reads with ves_get_parameter()\n"
         "                         (repeatable, or comma-separated)\n"
         "  --pacing lockstep|realtime  answer every Sensors tick (deterministic) or run on the\n"
         "                         node's own clock from the newest sensors [lockstep]\n"
         "  --speed X              realtime: simulated seconds per wall second [1]\n" +
         dds::dds_options_usage() +
         "  --on-sim-lost exit|wait  when sim_node disappears: exit (code 3) or wait for a new\n"
         "                         one [exit]\n"
         "  --wait-timeout S       give up (code 4) if no sim_node appears within S seconds [-1:\n"
         "                         wait forever]\n"
         "  --quiet                only errors\n"
         "  --help                 this text\n"
         "Exit codes: 0 sim finished, 1 error, 2 usage, 3 sim lost, 4 no sim, 130 interrupted.\n";
}

FlightNodeOptions parse_flight_node_options(const std::vector<std::string>& args) {
  FlightNodeOptions o;
  o.dds.node_name = "flight_node";
  std::vector<std::string> parameters;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size()) throw std::invalid_argument("option " + a + " needs a value");
      return args[++i];
    };
    try {
      if (dds::take_dds_option(args, i, o.dds)) continue;
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("option ") + e.what());
    }
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--list-algorithms") {
      o.list_algorithms = true;
    } else if (a == "--algorithm") {
      o.algorithm = value();
    } else if (a == "--param") {
      parameters.push_back(value());
    } else if (a == "--pacing") {
      const std::string p = value();
      if (p != "lockstep" && p != "realtime")
        throw std::invalid_argument("option --pacing: '" + p + "' is not lockstep or realtime");
      o.realtime = p == "realtime";
    } else if (a == "--speed") {
      o.speed = number(a, value());
      if (!(o.speed > 0)) throw std::invalid_argument("option --speed: must be positive");
    } else if (a == "--on-sim-lost") {
      const std::string p = value();
      if (p != "exit" && p != "wait")
        throw std::invalid_argument("option --on-sim-lost: '" + p + "' is not exit or wait");
      o.exit_on_sim_lost = p == "exit";
    } else if (a == "--wait-timeout") {
      o.wait_timeout_s = number(a, value());
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      throw std::invalid_argument("unknown option '" + a + "' (see --help)");
    }
  }
  try {
    o.parameters = parse_algorithm_parameters(parameters);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("option --param: ") + e.what());
  }
  return o;
}

}  // namespace ves::flight
