// The flight algorithms flight_node (and sim_node, in-process) can run: the built-in examples of
// flight_node/algorithms/ and user algorithms loaded from a shared library with dlopen.
#pragma once

#include <string>
#include <vector>

#include "flight_runner.hpp"

namespace ves::flight {

// Names of the built-in algorithms (flight_node/algorithms/*.c).
std::vector<std::string> builtin_algorithm_names();

// A built-in algorithm by name, or a shared library by path (anything containing '/' or ending
// in ".so"), which must export flight_step() and may export flight_init() and the state hook
// (flight_state_size/_save/_restore: all three or none) and flight_api_version() (then it must
// return this build's VES_FLIGHT_API_VERSION). A path with '/' must name an existing file; a
// bare name is looked up by dlopen on the library search path. The library stays
// loaded for the life of the process; it resolves the C API from the host program (built with
// exported symbols). Throws std::invalid_argument naming the algorithm and the reason.
Algorithm find_algorithm(const std::string& name_or_path);

}  // namespace ves::flight
