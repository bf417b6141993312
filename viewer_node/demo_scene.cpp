// Synthetic demo Scenes (see demo_scene.hpp). Shapes and time series are smooth closed-form
// functions of time, so the same time gives the same Scene (deterministic tests).
#include "demo_scene.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace ves::viewer {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Solar wind of the demo at time t [s]: speed [m/s] and density [1/m^3] (smooth, OMNI-like).
double demo_speed(double t) {
  return 420e3 + 60e3 * std::sin(2 * kPi * t / 20000) + 20e3 * std::sin(2 * kPi * t / 3100);
}
double demo_density(double t) {
  return 7e6 * std::exp(0.9 * std::sin(2 * kPi * t / 15000) + 0.3 * std::sin(2 * kPi * t / 2300));
}
double demo_gun_voltage(double t) {
  return 20e3 * (0.8 + 0.2 * std::sin(2 * kPi * t / 7200));
}
// A 40-minute data gap every 5 hours of 1-minute samples.
bool demo_gap(long k) {
  const long m = ((k % 300) + 300) % 300;
  return m >= 120 && m < 160;
}

}  // namespace

SceneSnapshot make_rig_scene(const RigDemoParams& p, double t) {
  SceneSnapshot snap;
  SceneData& s = snap.data;
  s.time_s = t;
  s.tick = static_cast<std::uint64_t>(std::max(0.0, t / 5.0));
  s.spin_period_s = p.spin_period_s;
  const double spin = 2 * kPi * t / p.spin_period_s;
  const double r_sc = 1.0;  // spacecraft radius [m]
  const double L = p.length_m;
  s.tethers.resize(static_cast<std::size_t>(p.nw));
  s.remote_units_m.resize(static_cast<std::size_t>(p.nw));
  s.potdrops_V.resize(static_cast<std::size_t>(p.nw));
  std::vector<Vec3d> radial(static_cast<std::size_t>(p.nw));
  for (int w = 0; w < p.nw; ++w) {
    const double phi = 2 * kPi * w / p.nw + spin;
    const Vec3d u{0, std::cos(phi), std::sin(phi)};     // radial in the spin plane (normal +x)
    const Vec3d e_t{0, -std::sin(phi), std::cos(phi)};  // along the spin
    radial[static_cast<std::size_t>(w)] = u;
    auto& line = s.tethers[static_cast<std::size_t>(w)];
    line.resize(static_cast<std::size_t>(p.np));
    for (int i = 0; i < p.np; ++i) {
      const double f = static_cast<double>(i) / (p.np - 1);
      const double r = r_sc + (L - r_sc) * f;
      const double cone = 0.05 * L * std::pow(f, 1.3);  // bent downwind by the sail force
      const double wave = 0.01 * L * std::sin(kPi * f) * std::sin(3 * phi + 1e-3 * t);
      line[static_cast<std::size_t>(i)] = {cone, r * u[1] + wave * e_t[1],
                                           r * u[2] + wave * e_t[2]};
    }
    s.remote_units_m[static_cast<std::size_t>(w)] = line.back();
    s.potdrops_V[static_cast<std::size_t>(w)] = 300 + 250 * std::sin(2 * phi);
  }
  if (p.auxtethers) {
    for (int w = 0; w < p.nw; ++w) {
      const Vec3d& a = s.remote_units_m[static_cast<std::size_t>(w)];
      const Vec3d& b = s.remote_units_m[static_cast<std::size_t>((w + 1) % p.nw)];
      Polyline line;
      for (int i = 0; i <= 8; ++i) {
        const double f = i / 8.0;
        const double sag = 1.0 - 0.004 * std::sin(kPi * f);  // pulled slightly inward
        line.push_back({a[0] + f * (b[0] - a[0]), sag * (a[1] + f * (b[1] - a[1])),
                        sag * (a[2] + f * (b[2] - a[2]))});
      }
      s.auxtethers.push_back(line);
    }
  }
  if (p.extratethers) {
    for (int w = 0; w < p.nw; ++w) {
      const Vec3d& tip = s.remote_units_m[static_cast<std::size_t>(w)];
      const Vec3d& u = radial[static_cast<std::size_t>(w)];
      Polyline line;
      for (int i = 0; i <= 5; ++i) {
        const double d = 0.25 * L * i / 5.0;
        line.push_back({tip[0] + 0.02 * d, tip[1] + d * u[1], tip[2] + d * u[2]});
      }
      s.extratethers.push_back(line);
    }
  }
  s.spacecraft_m = {0, 0, 0};
  snap.solar_wind_epoch_s = 946684800.0;  // 2000-01-01 00:00 UTC (Table 1 yyyymmdd default)
  const double sw_angle = 0.06 * std::sin(2 * kPi * t / 9000);  // [rad]
  s.wind_direction = {std::cos(sw_angle), std::sin(sw_angle), 0};
  s.delta_v_m_s = {1e-3 * t, 2e-5 * t, 0};
  s.gun_voltage_V = demo_gun_voltage(t);
  char info[160];
  std::snprintf(info, sizeof info, "Demo rig: %d tethers x %.0f km, %d points each (no physics)",
                p.nw, L / 1e3, p.np);
  s.info = info;
  s.message = "flight algorithm: spin control running";

  // Solar wind: known in advance (OMNI data), so the panel shows the future half too.
  const long k0 = static_cast<long>(std::ceil((t - p.history_half_span_s) / p.history_cadence_s));
  const long k1 = static_cast<long>(std::floor((t + p.history_half_span_s) / p.history_cadence_s));
  for (long k = k0; k <= k1; ++k) {
    const double tk = static_cast<double>(k) * p.history_cadence_s;
    s.solar_wind_history.push_back({tk, demo_density(tk), demo_speed(tk), demo_gap(k)});
    if (tk <= t) {
      const double thrust = 0.55 * demo_speed(tk) / 420e3 * demo_gun_voltage(tk) / 20e3 *
                            std::sqrt(demo_density(tk) / 7e6);
      s.thrust_history.push_back({tk, thrust, demo_gun_voltage(tk)});
    }
  }
  if (p.nan_points) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double inf = std::numeric_limits<double>::infinity();
    if (p.nw > 5 && p.np > 10) {
      s.tethers[3][10] = {nan, nan, nan};
      for (auto& point : s.tethers[5]) point[0] = nan;
      s.tethers[1][p.np - 1][2] = inf;
      s.remote_units_m[4] = {nan, 0, nan};
    }
    if (!s.potdrops_V.empty()) s.potdrops_V[0] = nan;
    if (!s.auxtethers.empty()) s.auxtethers[2][3] = {nan, nan, nan};
    if (s.solar_wind_history.size() > 10) {
      s.solar_wind_history[5].time_s = nan;
      s.solar_wind_history[8].speed_m_s = nan;
      s.solar_wind_history[9].density_m3 = -1;
    }
    if (!s.thrust_history.empty()) s.thrust_history.back().thrust_N = inf;
    s.delta_v_m_s[1] = nan;
  }
  return snap;
}

SceneSnapshot make_lua_scene(const LuaDemoParams& p, double t) {
  SceneSnapshot snap;
  SceneData& s = snap.data;
  s.time_s = t;
  s.spin_period_s = p.spin_period_s;
  const double spin = 2 * kPi * t / p.spin_period_s;
  const double L = p.length_m;
  snap.window_title = "12-tether E-sail (Lua model demo)";
  snap.rcamera_m = 3 * L;  // esail12.lua: rcamera = 3 * L

  SceneBodyData hub;
  hub.type = "box";
  hub.position_m = {0, 0, 0};
  hub.size_m = {2, 2, 1};
  hub.colour_rgb = {0.9, 0.25, 0.2};
  hub.attitude_q = {std::cos(spin / 2), 0, 0, std::sin(spin / 2)};
  s.bodies.push_back(hub);
  std::vector<Vec3d> tips;
  for (int j = 0; j < p.tethers; ++j) {
    const double phi = 2 * kPi * j / p.tethers + spin;
    const Vec3d u{std::cos(phi), std::sin(phi), 0};  // spin plane x-y
    Polyline line{{0, 0, 0}};
    for (int i = 1; i <= p.chain_masses; ++i) {
      const double f = static_cast<double>(i) / (p.chain_masses + 1);
      // Slight lag behind the spin along the chain (bending), and an out-of-plane wave.
      const double lag = -0.03 * std::sin(kPi * f);
      const Vec3d pos{L * f * (u[0] - lag * u[1]), L * f * (u[1] + lag * u[0]),
                      0.02 * L * std::sin(kPi * f) * std::sin(2 * phi)};
      SceneBodyData m;
      m.type = "pointmass";
      m.position_m = pos;
      m.size_m = {0, 0, 0};
      m.colour_rgb = {0.55, 0.75, 1.0};
      s.bodies.push_back(m);
      line.push_back(pos);
    }
    SceneBodyData ru;
    ru.type = "cylinder";
    ru.position_m = {L * u[0], L * u[1], 0};
    ru.size_m = {0.5, 1.0, 0};
    ru.colour_rgb = {0.2, 0.9, 0.3};
    ru.attitude_q = {1, 0, 0, 0};
    s.bodies.push_back(ru);
    line.push_back(ru.position_m);
    s.tethers.push_back(line);
    tips.push_back(ru.position_m);
  }
  // Remote Units are bodies here (drawn in their colour), so remote_units_m stays empty.
  for (int j = 0; j < p.tethers; ++j)
    s.auxtethers.push_back(
        {tips[static_cast<std::size_t>(j)], tips[static_cast<std::size_t>((j + 1) % p.tethers)]});
  s.wind_direction = {1, 0, 0};
  s.info = "Lua model: esail12-like, 12 auxtethered tethers of 2.4 km (demo)";
  return snap;
}

}  // namespace ves::viewer
