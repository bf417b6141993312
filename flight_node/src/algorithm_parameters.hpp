// Algorithm parameters: NAME=VALUE numbers a user gives a flight algorithm on the command line
// (flight_node --param, sim_node algorithm_param), read by it with ves_get_parameter().
#pragma once

#include <map>
#include <string>
#include <vector>

namespace ves::flight {

using AlgorithmParameters = std::map<std::string, double>;

// Parses "NAME=VALUE" items (each item may hold several, comma-separated). NAME: letters,
// digits, '_' (not starting with a digit); VALUE: a finite decimal number. A NAME given twice
// is an error. Throws std::invalid_argument naming the bad item and why.
AlgorithmParameters parse_algorithm_parameters(const std::vector<std::string>& items);

}  // namespace ves::flight
