// FlightRunner implementation (flight_runner.hpp).
#include "flight_runner.hpp"

#include <cmath>
#include <stdexcept>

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

}  // namespace

FlightRunner::FlightRunner(Algorithm algorithm) : algorithm_(std::move(algorithm)) {
  if (algorithm_.step == nullptr)
    throw std::invalid_argument("ves::flight::FlightRunner: algorithm '" + algorithm_.name +
                                "' has no flight_step()");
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
  ApiContext context{&sensors, &limits_, &actuators_};
  ContextScope scope(&context);
  if (!initialised_) {
    initialised_ = true;
    if (algorithm_.init != nullptr) algorithm_.init();
  }
  algorithm_.step();
  return actuators_;
}

}  // namespace ves::flight
