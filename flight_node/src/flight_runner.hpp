// FlightRunner: runs a plain-C flight algorithm against one Sensors sample and collects the
// commands it issues through the vesflight.h C API. No DDS: flight_node wraps it with
// ves::dds::FlightBridge, and sim_node uses it directly for in-process (`--pacing free`) runs,
// so both paths issue bitwise identical commands for the same sensors.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "algorithm_parameters.hpp"
#include "messages.hpp"

namespace ves::flight {

// The entry points of one algorithm (vesflight.h). init may be null. The state hook
// (flight_state_size/_save/_restore) is optional: all three pointers, or none.
struct Algorithm {
  std::string name;
  void (*init)(void) = nullptr;
  void (*step)(void) = nullptr;
  std::size_t (*state_size)(void) = nullptr;
  int (*state_save)(void* buf, std::size_t size) = nullptr;
  int (*state_restore)(const void* buf, std::size_t size) = nullptr;
};

// The vesflight.h names of the state hook functions `algorithm` lacks although it has others,
// e.g. "flight_state_restore()"; empty if it has all three or none.
std::string missing_state_hook_functions(const Algorithm& algorithm);

class FlightRunner {
 public:
  // Throws std::invalid_argument if algorithm.step is null or the state hook is incomplete.
  explicit FlightRunner(Algorithm algorithm);

  // The hardware limits the C API clamps with (the sim's HardwareLimits sample).
  // Throws std::invalid_argument if a limit is NaN or negative where it must not be, or Nw < 0.
  void set_limits(const HardwareLimitsData& limits);
  bool has_limits() const { return has_limits_; }
  // Forgets the limits (a new sim run brings its own; step() throws until set_limits()).
  void clear_limits() { has_limits_ = false; }
  const HardwareLimitsData& limits() const { return limits_; }

  // The parameters ves_get_parameter() returns (none by default).
  void set_parameters(AlgorithmParameters parameters) { parameters_ = std::move(parameters); }

  // One tick: on the first call after construction or reset(), flight_init() runs first, then
  // flight_step(). Returns the Actuators for sensors.tick (valid until the next call), with
  // has_state_hook, and flight_state = save_state() if sensors.flight_state_requested and the
  // algorithm has the hook. Throws std::logic_error without limits, std::invalid_argument if
  // the sensors do not have Nw tethers, std::runtime_error if a requested save fails.
  const ActuatorsData& step(const SensorsData& sensors);

  // Makes the next step() call flight_init() again (a new simulation run).
  void reset() { initialised_ = false; }
  const Algorithm& algorithm() const { return algorithm_; }

  // The algorithm has the state hook (vesflight.h flight_state_size/_save/_restore).
  bool has_state_hook() const { return algorithm_.state_size != nullptr; }
  // Everything that decides the commands of the next steps (besides the limits and sensors the
  // sim sends again): the algorithm's state and whether flight_init() already ran, in an
  // envelope naming the algorithm (flight_state_envelope.hpp). The C API layer keeps nothing
  // between steps. Throws std::logic_error without a hook, std::runtime_error if the algorithm
  // fails to save or its state is larger than kMaxFlightStateBytes.
  std::vector<std::uint8_t> save_state() const;
  // Continues from a save_state() of this algorithm (in any process): the next step() gives
  // what the saved run's next step gave (flight_init() only if it had not run there yet).
  // Throws std::invalid_argument naming the reason if there is no hook or `state` is not a
  // state of this algorithm (truncated, garbage, another algorithm's, refused by it); then
  // nothing is changed.
  void restore_state(const std::vector<std::uint8_t>& state);
  // The algorithm's name in a saved state: a built-in's name, a library's file name (so a
  // library may be given by another path).
  std::string state_name() const;

 private:
  Algorithm algorithm_;
  HardwareLimitsData limits_;
  bool has_limits_ = false;
  bool initialised_ = false;
  ActuatorsData actuators_;
  AlgorithmParameters parameters_;
};

// The API context the C functions read and append to (internal; flight_api.cpp).
struct ApiContext {
  const SensorsData* sensors = nullptr;
  const HardwareLimitsData* limits = nullptr;
  ActuatorsData* actuators = nullptr;
  const AlgorithmParameters* parameters = nullptr;
};
// Installs `context` for the calling thread (nullptr: none); returns the previous one.
ApiContext* ves_set_api_context(ApiContext* context);

}  // namespace ves::flight
