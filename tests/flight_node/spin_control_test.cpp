// spin_control.c against a toy rig (not the string engine; the lead tests that later):
// a rigid rotor of Nw tethers spinning about +x with a disturbance torque, and out-of-plane
// tether oscillations s_w'' = -Omega^2 (s_w - c V_w / V_gun) driven by a wind force
// proportional to each tether's voltage V_w = V_gun - potdrop_w (Janhunen 2009: dF/dz ~ V).
// The controlled quantities must converge where the uncontrolled run (constant_voltage) does not.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "algorithm_registry.hpp"
#include "flight_node/flight_test_limits.hpp"
#include "flight_runner.hpp"
#include "hardware_clamp.hpp"

namespace {

struct ToyRig {
  int nw = 12;
  double length_m = 20e3;            // [m]
  double tip_mass_kg = 0.35;         // rotor inertia per tether m L^2
  double omega = 2 * M_PI / 2500.0;  // [rad/s]
  double disturbance_torque_Nm = 0;  // total [N m], spins the rig up
  double current_A = 5e-5;           // tether current, constant [A]
  double coning = 0.02;              // equilibrium out-of-plane s at full voltage
  std::vector<double> phase, s, sdot, resistance_Ohm, thrust_N;
  double gun_voltage_V = 0;

  ToyRig() {
    for (int w = 0; w < nw; ++w) {
      phase.push_back(2 * M_PI * w / nw);
      // Initial out-of-plane oscillation, alternating tethers (a non-coning mode).
      s.push_back(coning + (w % 2 == 0 ? 0.01 : -0.01));
      sdot.push_back(0);
      resistance_Ohm.push_back(0);
      thrust_N.push_back(0);
    }
  }
  ves::SensorsData sensors(std::uint64_t k, double t) const {
    ves::SensorsData out;
    out.tick = k;
    out.time_s = t;
    for (int w = 0; w < nw; ++w) {
      ves::TetherSensorData ts;
      const double c = std::sqrt(1 - s[w] * s[w]);
      ts.tip_direction = {s[w], c * std::cos(phase[w]), c * std::sin(phase[w])};
      ts.potdrop_V = current_A * resistance_Ohm[w];
      ts.outlet_length_m = length_m;
      out.tethers.push_back(ts);
    }
    out.ion_velocity_m_s = {400e3, 0, 0};
    out.ion_density_m3 = 7e6;
    return out;
  }
  void apply(const ves::ActuatorsData& a, const ves::HardwareLimitsData& limits) {
    if (a.gun_set) gun_voltage_V = a.gun_voltage_V;
    for (const auto& c : a.commands) {
      if (c.kind == ves::CommandKind::kResistance)
        resistance_Ohm[c.tether] = ves::clamp_resistance(limits, c.arg0).value;
      if (c.kind == ves::CommandKind::kThrustScalar) thrust_N[c.tether] = c.arg0;
    }
  }
  // Advances dt with substeps (symplectic Euler).
  void advance(double dt) {
    const int n = 50;
    const double h = dt / n;
    const double inertia = nw * tip_mass_kg * length_m * length_m;
    for (int i = 0; i < n; ++i) {
      double torque = disturbance_torque_Nm;
      for (int w = 0; w < nw; ++w) torque += thrust_N[w] * length_m;
      omega += h * torque / inertia;
      for (int w = 0; w < nw; ++w) {
        const double v = std::max(0.0, gun_voltage_V - current_A * resistance_Ohm[w]);
        const double s_eq = gun_voltage_V > 0 ? coning * v / gun_voltage_V : 0;
        sdot[w] += h * (-omega * omega * (s[w] - s_eq));
        s[w] += h * sdot[w];
        phase[w] += h * omega;
      }
    }
  }
  // Oscillation amplitude relative to the common coning motion (which the algorithm's
  // differential modulation does not act on) [-].
  double relative_amplitude() const {
    double mean = 0, mean_dot = 0, rms = 0;
    for (int w = 0; w < nw; ++w) {
      mean += s[w] / nw;
      mean_dot += sdot[w] / nw;
    }
    for (int w = 0; w < nw; ++w) {
      const double d = s[w] - mean;
      const double dv = (sdot[w] - mean_dot) / omega;
      rms += d * d + dv * dv;
    }
    return std::sqrt(rms / nw);
  }
};

struct Result {
  double omega0, omega_end, amplitude0, amplitude_end;
};

Result fly(const char* algorithm, double hours, double disturbance_torque_Nm) {
  ToyRig rig;
  rig.disturbance_torque_Nm = disturbance_torque_Nm;
  const ves::HardwareLimitsData limits = ves::test::flight_test_limits(rig.nw);
  ves::flight::FlightRunner runner(ves::flight::find_algorithm(algorithm));
  runner.set_limits(limits);
  Result r{rig.omega, 0, rig.relative_amplitude(), 0};
  const auto ticks = static_cast<std::uint64_t>(hours * 3600 / limits.dt_flightalgo_s);
  for (std::uint64_t k = 0; k < ticks; ++k) {
    const double t = static_cast<double>(k) * limits.dt_flightalgo_s;
    rig.apply(runner.step(rig.sensors(k, t)), limits);
    rig.advance(limits.dt_flightalgo_s);
  }
  r.omega_end = rig.omega;
  r.amplitude_end = rig.relative_amplitude();
  return r;
}

TEST(SpinControl, HoldsTheSpinRateAgainstADisturbanceTorque) {
  const Result free_run = fly("constant_voltage", 10, 30.0);
  const Result held = fly("spin_control", 10, 30.0);
  const double drift_free = std::abs(free_run.omega_end / free_run.omega0 - 1);
  const double drift_held = std::abs(held.omega_end / held.omega0 - 1);
  // Uncontrolled: the torque spins the rig up by tens of percent in 10 h.
  EXPECT_GT(drift_free, 0.1);
  // Controlled: proportional control leaves a small steady error.
  EXPECT_LT(drift_held, 0.1 * drift_free);
  std::printf("spin rate change in 10 h: uncontrolled %.3f, spin_control %.2e\n", drift_free,
              drift_held);
}

TEST(SpinControl, DampsOutOfPlaneOscillationsByTetherVoltages) {
  const Result free_run = fly("constant_voltage", 20, 0.0);
  const Result damped = fly("spin_control", 20, 0.0);
  // Uncontrolled, the toy oscillator is undamped: the amplitude stays.
  EXPECT_GT(free_run.amplitude_end, 0.8 * free_run.amplitude0);
  EXPECT_LT(damped.amplitude_end, 0.3 * damped.amplitude0);
  std::printf(
      "relative out-of-plane amplitude after 20 h: uncontrolled %.2f, spin_control "
      "%.2e (of the initial)\n",
      free_run.amplitude_end / free_run.amplitude0, damped.amplitude_end / damped.amplitude0);
}

}  // namespace
