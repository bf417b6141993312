// FlightRunner implementation (flight_runner.hpp).
#include "flight_runner.hpp"

#include <cmath>
#include <stdexcept>

#include "flight_state_envelope.hpp"

namespace ves::flight {

namespace {

// Installs an API context for the duration of one algorithm call (exception safe).
class ContextScope {
 public:
  explicit ContextScope(ApiContext* context) : previous_(ves_set_api_context(context)) {}
  ~ContextScope() { ves_set_api_context(previous_); }
  ContextScope(const ContextScope&) = delete;
  ContextScope& operator=(const ContextScope&) = delete;

 private:
  ApiContext* previous_;
};

void require_nonnegative(const char* name, double value) {
  if (!(value >= 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("ves::flight::FlightRunner::set_limits: ") + name +
                                " = " + std::to_string(value) + " must be finite and non-negative");
}

// A non-null buffer for the algorithm's state functions, also for a state of 0 bytes.
void* state_buffer(std::vector<std::uint8_t>& bytes) {
  static std::uint8_t empty;
  return bytes.empty() ? &empty : bytes.data();
}

}  // namespace

std::string missing_state_hook_functions(const Algorithm& algorithm) {
  const bool has[3] = {algorithm.state_size != nullptr, algorithm.state_save != nullptr,
                       algorithm.state_restore != nullptr};
  const char* names[3] = {"flight_state_size()", "flight_state_save()", "flight_state_restore()"};
  if (has[0] == has[1] && has[1] == has[2]) return "";
  std::string missing;
  for (int i = 0; i < 3; ++i)
    if (!has[i]) missing += (missing.empty() ? "" : " and ") + std::string(names[i]);
  return missing;
}

FlightRunner::FlightRunner(Algorithm algorithm) : algorithm_(std::move(algorithm)) {
  if (algorithm_.step == nullptr)
    throw std::invalid_argument("ves::flight::FlightRunner: algorithm '" + algorithm_.name +
                                "' has no flight_step()");
  const std::string missing = missing_state_hook_functions(algorithm_);
  if (!missing.empty())
    throw std::invalid_argument("ves::flight::FlightRunner: algorithm '" + algorithm_.name +
                                "' has an incomplete state hook: " + missing +
                                " missing (define all three flight_state_* functions or none)");
}

void FlightRunner::set_limits(const HardwareLimitsData& limits) {
  require_nonnegative("gun_maxcurrent", limits.gun_maxcurrent_A);
  require_nonnegative("gun_maxvoltage", limits.gun_maxvoltage_V);
  require_nonnegative("gun_perveance", limits.gun_perveance_A_V1_5);
  require_nonnegative("gun_maxpower", limits.gun_maxpower_W);
  require_nonnegative("max_resistance", limits.max_resistance_Ohm);
  require_nonnegative("reel_maxacc", limits.reel_maxacc_m_s2);
  require_nonnegative("dt_flightalgo", limits.dt_flightalgo_s);
  if (!std::isfinite(limits.reel_minspeed_m_s) || !std::isfinite(limits.reel_maxspeed_m_s) ||
      limits.reel_minspeed_m_s > limits.reel_maxspeed_m_s)
    throw std::invalid_argument("ves::flight::FlightRunner::set_limits: reel speed range [" +
                                std::to_string(limits.reel_minspeed_m_s) + ", " +
                                std::to_string(limits.reel_maxspeed_m_s) +
                                "] is not a finite, ordered interval");
  if (limits.nw < 0)
    throw std::invalid_argument("ves::flight::FlightRunner::set_limits: Nw = " +
                                std::to_string(limits.nw) + " is negative");
  limits_ = limits;
  has_limits_ = true;
}

const ActuatorsData& FlightRunner::step(const SensorsData& sensors) {
  if (!has_limits_)
    throw std::logic_error("ves::flight::FlightRunner::step: no hardware limits set (tick " +
                           std::to_string(sensors.tick) + ")");
  if (static_cast<std::int64_t>(sensors.tethers.size()) != limits_.nw)
    throw std::invalid_argument("ves::flight::FlightRunner::step: Sensors of tick " +
                                std::to_string(sensors.tick) + " have " +
                                std::to_string(sensors.tethers.size()) +
                                " tethers, the limits say Nw = " + std::to_string(limits_.nw));
  actuators_.commands.clear();  // keeps the capacity: no allocation per tick once warm
  actuators_.run_id = sensors.run_id;
  actuators_.tick = sensors.tick;
  actuators_.time_s = sensors.time_s;
  actuators_.gun_set = false;
  actuators_.gun_current_A = 0;
  actuators_.gun_voltage_V = 0;
  actuators_.has_state_hook = has_state_hook();
  actuators_.flight_state.clear();
  {
    ApiContext context{&sensors, &limits_, &actuators_, &parameters_};
    ContextScope scope(&context);
    if (!initialised_) {
      initialised_ = true;
      if (algorithm_.init != nullptr) algorithm_.init();
    }
    algorithm_.step();
  }
  if (sensors.flight_state_requested && actuators_.has_state_hook)
    actuators_.flight_state = save_state();
  return actuators_;
}

std::string FlightRunner::state_name() const {
  const std::string& name = algorithm_.name;
  const auto slash = name.find_last_of('/');
  return slash == std::string::npos ? name : name.substr(slash + 1);
}

std::vector<std::uint8_t> FlightRunner::save_state() const {
  if (!has_state_hook())
    throw std::logic_error("ves::flight::FlightRunner::save_state: algorithm '" + algorithm_.name +
                           "' has no state hook (flight_state_size/_save/_restore)");
  // The hook runs between steps: no API context (get_* return NaN, nothing can be commanded).
  ContextScope no_api(nullptr);
  const std::size_t size = algorithm_.state_size();
  if (size > kMaxFlightStateBytes)
    throw std::runtime_error("ves::flight::FlightRunner::save_state: algorithm '" +
                             algorithm_.name + "' wants to save " + std::to_string(size) +
                             " bytes, more than the " + std::to_string(kMaxFlightStateBytes) +
                             "-byte limit of a flight state");
  FlightStateContents contents;
  contents.algorithm = state_name();
  contents.flight_init_done = initialised_;
  contents.algorithm_state.resize(size);
  const int code = algorithm_.state_save(state_buffer(contents.algorithm_state), size);
  if (code != 0)
    throw std::runtime_error(
        "ves::flight::FlightRunner::save_state: flight_state_save() of "
        "algorithm '" +
        algorithm_.name + "' returned " + std::to_string(code) + " for " + std::to_string(size) +
        " bytes");
  auto envelope = encode_flight_state(contents);
  if (envelope.size() > kMaxFlightStateBytes)
    throw std::runtime_error("ves::flight::FlightRunner::save_state: the flight state of '" +
                             algorithm_.name + "' is " + std::to_string(envelope.size()) +
                             " bytes, more than the " + std::to_string(kMaxFlightStateBytes) +
                             "-byte limit");
  return envelope;
}

void FlightRunner::restore_state(const std::vector<std::uint8_t>& state) {
  const std::string where = "ves::flight::FlightRunner::restore_state: ";
  if (!has_state_hook())
    throw std::invalid_argument(where + "algorithm '" + algorithm_.name +
                                "' has no state hook (flight_state_size/_save/_restore); a "
                                "flight state cannot be restored into it");
  FlightStateContents contents;
  try {
    contents = decode_flight_state(state);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(where + e.what() + "; not restored into algorithm '" +
                                algorithm_.name + "'");
  }
  if (contents.algorithm != state_name())
    throw std::invalid_argument(where + "the flight state was saved by algorithm '" +
                                contents.algorithm + "'; it cannot be restored into algorithm '" +
                                state_name() + "'");
  ContextScope no_api(nullptr);  // between steps, as save_state()
  const std::size_t size = contents.algorithm_state.size();
  const int code = algorithm_.state_restore(state_buffer(contents.algorithm_state), size);
  if (code != 0)
    throw std::invalid_argument(where + "algorithm '" + algorithm_.name +
                                "' refused its flight state of " + std::to_string(size) +
                                " bytes (flight_state_restore() returned " + std::to_string(code) +
                                ": wrong size or version?)");
  initialised_ = contents.flight_init_done;
}

}  // namespace ves::flight
