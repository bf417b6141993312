// The error type of the bodies engine: bad input to an API call, or a simulation that blew up.
#pragma once

#include <stdexcept>
#include <string>

namespace ves {

// Thrown by the bodies engine for bad input (the message names the call, the value and why) and
// for a failed integration (the message names the time and the body). The engine state is left
// exactly as it was before the failing call (for a blow-up: the last good state).
class ModelError : public std::invalid_argument {
 public:
  explicit ModelError(const std::string& message) : std::invalid_argument(message) {}
};

}  // namespace ves
