// Plausible synthetic Scenes for the viewer's tests, benchmarks and --demo mode (no physics:
// shapes only, so the screen can be checked without a sim_node).
//   rig: the default VESVISION-v2 rig: Nw = 70 tethers of 20 km as 30-point polylines in a
//        slowly spinning plane facing the wind (slightly coned downwind), Remote Units, auxiliary
//        and extra tethers, solar wind along +x, rolling solar wind history with flagged gaps,
//        thrust and gun voltage history, potdrops, delta-v, gun voltage, info and message.
//   lua: a VESVISION-v3 Lua model: a 12-tether auxtethered sail of 2.4 km (esail12.lua-like),
//        tethers as chains of point masses, a box hub and cylinder Remote Units, rcamera = 3 L.
#pragma once

#include "viewer_model.hpp"

namespace ves::viewer {

struct RigDemoParams {
  int nw = 70;                  // tethers
  int np = 30;                  // points per tether
  double length_m = 20e3;       // tether length [m]
  double spin_period_s = 2500;  // [s] (seed Table 1 spinperiod)
  bool auxtethers = true;
  bool extratethers = true;
  double history_half_span_s = 3 * 3600.0;  // solar wind samples from t - span to t + span
  double history_cadence_s = 60;            // OMNI 1-minute data
  bool nan_points = false;                  // put NaN into some positions (bad-input tests)
};

struct LuaDemoParams {
  int tethers = 12;
  int chain_masses = 10;   // point masses per tether
  double length_m = 2400;  // [m] (seed section 4: tether length 2.4 km)
  double spin_period_s = 600;
};

SceneSnapshot make_rig_scene(const RigDemoParams& params, double time_s);
SceneSnapshot make_lua_scene(const LuaDemoParams& params, double time_s);

}  // namespace ves::viewer
