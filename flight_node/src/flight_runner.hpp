// FlightRunner: runs a plain-C flight algorithm against one Sensors sample and collects the
// commands it issues through the vesflight.h C API. No DDS: flight_node wraps it with
// ves::dds::FlightBridge, and sim_node uses it directly for in-process (`--pacing free`) runs,
// so both paths issue bitwise identical commands for the same sensors.
#pragma once

#include <string>

#include "messages.hpp"

namespace ves::flight {

// The entry points of one algorithm (vesflight.h). init may be null.
struct Algorithm {
  std::string name;
  void (*init)(void) = nullptr;
  void (*step)(void) = nullptr;
};

class FlightRunner {
 public:
  // Throws std::invalid_argument if algorithm.step is null.
  explicit FlightRunner(Algorithm algorithm);

  // The hardware limits the C API clamps with (the sim's HardwareLimits sample).
  // Throws std::invalid_argument if a limit is NaN or negative where it must not be, or Nw < 0.
  void set_limits(const HardwareLimitsData& limits);
  bool has_limits() const { return has_limits_; }
  // Forgets the limits (a new sim run brings its own; step() throws until set_limits()).
  void clear_limits() { has_limits_ = false; }
  const HardwareLimitsData& limits() const { return limits_; }

  // One tick: on the first call after construction or reset(), flight_init() runs first, then
  // flight_step(). Returns the Actuators for sensors.tick (valid until the next call).
  // Throws std::logic_error without limits, std::invalid_argument if the sensors do not have
  // Nw tethers.
  const ActuatorsData& step(const SensorsData& sensors);

  // Makes the next step() call flight_init() again (a new simulation run).
  void reset() { initialised_ = false; }
  const Algorithm& algorithm() const { return algorithm_; }

 private:
  Algorithm algorithm_;
  HardwareLimitsData limits_;
  bool has_limits_ = false;
  bool initialised_ = false;
  ActuatorsData actuators_;
};

// The API context the C functions read and append to (internal; flight_api.cpp).
struct ApiContext {
  const SensorsData* sensors = nullptr;
  const HardwareLimitsData* limits = nullptr;
  ActuatorsData* actuators = nullptr;
};
// Installs `context` for the calling thread (nullptr: none); returns the previous one.
ApiContext* ves_set_api_context(ApiContext* context);

}  // namespace ves::flight
