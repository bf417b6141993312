// The reference flight algorithm (flight_node/algorithms/reference.c, docs/flight_algorithms.md)
// flies every flight mode of seed Table 2 on the string engine's rig with the full electric
// model: in-process free runs of a 12-tether rig of 20 km tethers (15 points each) in the
// constant wind. The spin axis is the ground truth: the unit angular momentum about the centre
// of mass (the time series' spin_axis columns); the algorithm sees only its sensors.
//
// Expected turn rate (docs/flight_algorithms.md): with the modulation amplitude a the mean torque
// is a F L cos(alpha) / 4 (F the sail's thrust, L the tether length) against the angular momentum
// N (m_RU + lambda L / 3) L^2 Omega, i.e. about 9 deg/h for this rig at a = 0.5 once the gun is
// at full voltage (the 70-tether default rig has the same ratio: both scale with N).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app_test_util.hpp"

namespace ves::app {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = kPi / 180.0;

io::SimOptions reference_rig(const std::vector<std::string>& extra) {
  std::vector<std::string> o = {"Nw=12", "Np=15", "threads=1", "eventfile="};
  o.insert(o.end(), extra.begin(), extra.end());
  return test::make_options(o);
}

Vec3 spin_axis(const StringSimulation& sim) {
  return sim.rig().angular_momentum_cm().normalized();
}

double angle_deg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b)) / kDeg;
}

struct Flight {
  Vec3 axis_at_clear, axis_end;  // spin axis at t_clear_s and at the end
};

// Flies `script` (event lines) to t_end_s; records the spin axis at t_clear_s.
Flight fly(const std::vector<std::string>& options, const std::string& script, double t_clear_s,
           double t_end_s, const std::string& name) {
  const auto dir = test::temp_dir("reference_" + name);
  const std::string events = (dir / "modes.ves").string();
  test::write_file(events, script);
  std::vector<std::string> o = options;
  o.push_back("eventfile=" + events);
  StringSimulation sim(reference_rig(o), /*write_outputs=*/false);
  Flight f;
  test::run_free(sim, "reference", t_end_s, [&](const SensorsData& s) {
    if (std::abs(s.time_s - t_clear_s) < 1e-9) f.axis_at_clear = spin_axis(sim);
  });
  f.axis_end = spin_axis(sim);
  std::filesystem::remove_all(dir);
  return f;
}

// Each turning mode turns the spin axis toward its direction (docs: +1 toward +y, -1 toward -y,
// +2 toward +z, -2 toward -z), about the right axis, at the expected rate; clearing the mode
// stops the turn and the attitude holds.
TEST(ReferenceAlgorithm, TurningModesTurnTheRightWayAndStop) {
  constexpr double kClear_s = 3.0 * 3600.0, kEnd_s = 4.0 * 3600.0;
  const struct {
    const char* mode;
    Vec3 toward;  // the direction the spin axis leaves +x for
  } cases[] = {{"+1", {0, 1, 0}}, {"-1", {0, -1, 0}}, {"+2", {0, 0, 1}}, {"-2", {0, 0, -1}}};
  for (const auto& c : cases) {
    const Flight f = fly({},
                         std::string("t=0 request turning ") + c.mode +
                             "\nt=" + std::to_string(kClear_s) + " request turning 0\n",
                         kClear_s, kEnd_s, std::string("turn") + c.mode);
    const double tilt_deg = angle_deg(f.axis_at_clear, Vec3(1, 0, 0));
    const double along = f.axis_at_clear.dot(c.toward);
    const Vec3 other = Vec3(0, 1, 1) - c.toward.cwiseAbs();  // the other transverse axis
    const double across = std::abs(f.axis_at_clear.dot(other));
    const double drift_deg = angle_deg(f.axis_end, f.axis_at_clear);
    std::printf(
        "turning %s: tilt %.2f deg in 3 h (along %.4f, across %.4f), then %.2f deg in "
        "the hour after the mode was cleared\n",
        c.mode, tilt_deg, along, across, drift_deg);
    // The gun ramps up over the first ~3400 s, so 3 h give about 2.2 h of full rate: >= 12 deg
    // at the expected ~9 deg/h, and not more than the full 3 h at 1.5x that rate.
    EXPECT_GT(tilt_deg, 12.0) << c.mode;
    EXPECT_LT(tilt_deg, 40.0) << c.mode;
    EXPECT_GT(along, 0.9 * std::sin(tilt_deg * kDeg)) << c.mode;   // toward the mode's direction
    EXPECT_LT(across, 0.2 * std::sin(tilt_deg * kDeg)) << c.mode;  // about the mode's axis
    // Held after the clear: the estimate lags the turn by ~0.5 deg (RF_AXIS_FILTER_S), which
    // the hold loop takes back.
    EXPECT_LT(drift_deg, 2.0) << c.mode;
  }
}

// sail_angle_deg ends the turn by itself at the commanded sail angle and holds it.
TEST(ReferenceAlgorithm, TurnStopsAtCommandedSailAngle) {
  constexpr double kEnd_s = 5.0 * 3600.0;
  const Flight f = fly({"algorithm_param=sail_angle_deg=15"}, "t=0 request turning +2\n", kEnd_s,
                       kEnd_s, "sail_angle");
  const double sail_deg = angle_deg(f.axis_end, Vec3(1, 0, 0));
  std::printf("commanded 15 deg, sail angle after 5 h: %.2f deg\n", sail_deg);
  EXPECT_NEAR(sail_deg, 15.0, 1.0);
}

// Inclined wind (SWangle = 30 deg: the Sun-facing sail is at 30 deg to the wind). Holding the
// attitude with a uniform voltage, the thrust leaves the wind by the flat-sail deflection
// alpha - atan(tan(alpha) / 2) = 13.9 deg; the on-off inclined thrust mode turns it further
// toward the sail normal (arXiv:1411.4440: close to alpha).
TEST(ReferenceAlgorithm, InclinedThrustModeAmplifiesTheThrustAngle) {
  constexpr double kEnd_s = 4.0 * 3600.0;
  const double alpha = 30.0 * kDeg;
  const double flat_deg = (alpha - std::atan(std::tan(alpha) / 2.0)) / kDeg;
  const Vec3 wind(std::cos(alpha), std::sin(alpha), 0.0);
  const auto thrust_angle = [&](const std::string& script, const std::string& name) {
    const auto dir = test::temp_dir("reference_" + name);
    const std::string events = (dir / "modes.ves").string();
    test::write_file(events, script);
    StringSimulation sim(reference_rig({"SWangle=30", "eventfile=" + events}), false);
    double sum = 0, sail = 0;
    int n = 0;
    test::run_free(sim, "reference", kEnd_s, [&](const SensorsData& s) {
      if (s.time_s < kEnd_s - 3600.0) return;
      sum += angle_deg(sim.rig().observables().thrust_N, wind);
      sail += angle_deg(spin_axis(sim), wind);
      ++n;
    });
    std::filesystem::remove_all(dir);
    std::printf("%s: thrust angle %.2f deg, sail angle %.2f deg (last hour)\n", name.c_str(),
                sum / n, sail / n);
    EXPECT_NEAR(sail / n, 30.0, 1.0) << name;  // the attitude is held in both modes
    return sum / n;
  };
  const double continuous_deg = thrust_angle("", "continuous");
  const double on_off_deg = thrust_angle("t=0 request inclined_thrust on\n", "on_off");
  EXPECT_NEAR(continuous_deg, flat_deg, 1.5);
  EXPECT_GT(on_off_deg, continuous_deg + 5.0);
  EXPECT_LT(on_off_deg, 30.0 + 1.0);
}

}  // namespace
}  // namespace ves::app

namespace ves::app {
namespace {

// Under sensor noise (0.5 % relative, 5 mrad on the camera) and a tether cut half-way through,
// the turn goes on: the cut tether is left out of every estimate and command.
TEST(ReferenceAlgorithm, TurnsOnUnderNoiseAndACutTether) {
  constexpr double kEnd_s = 3.0 * 3600.0;
  const Flight f = fly({"sensor_noise=0.005", "seed=7"},
                       "t=0 request turning +1\nt=5400 cut_tether 5\n", kEnd_s, kEnd_s, "noisy_cut");
  const double tilt_deg = angle_deg(f.axis_end, Vec3(1, 0, 0));
  std::printf("noise and a cut: tilt %.2f deg in 3 h, toward +y %.4f\n", tilt_deg,
              f.axis_end.y());
  EXPECT_GT(tilt_deg, 10.0);
  EXPECT_GT(f.axis_end.y(), 0.9 * std::sin(tilt_deg * kDeg));
}

}  // namespace
}  // namespace ves::app
