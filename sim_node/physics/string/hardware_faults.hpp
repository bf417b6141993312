// Hardware faults of the electron gun, the potentiometers and the Remote Unit thrusters of the
// string engine's rig (docs/faults.md; reel faults are ReelFault in reel.hpp). Plain overrides
// held by StringRig outside its state: sim_node's fault schedule sets them at every fault start
// and clear and again after a checkpoint restore.
#pragma once

#include <vector>

namespace ves {

struct GunFault {
  bool off = false;    // no beam at all (I = V = 0), whatever is commanded
  bool stuck = false;  // the beam stays at (stuck_current_A, stuck_voltage_V)
  double stuck_current_A = 0.0, stuck_voltage_V = 0.0;
  // Degraded gun: its limits gun_maxcurrent, gun_maxvoltage, gun_maxpower scaled, each in (0, 1].
  double current_factor = 1.0, voltage_factor = 1.0, power_factor = 1.0;
};

enum class PotentiometerFaultMode : int {
  kNone = 0,
  kOpen = 1,   // no connection: the tether floats, no current; the drop reads V_sc
  kShort = 2,  // R = 0 whatever is set
  kStuck = 3,  // R = stuck_Ohm whatever is set
};

struct PotentiometerFault {
  PotentiometerFaultMode mode = PotentiometerFaultMode::kNone;
  double stuck_Ohm = 0.0;
};

struct ThrusterFault {
  bool off = false;       // no thrust whatever is commanded
  bool stuck_on = false;  // stuck_thrust_N along the direction of rotation, always
  double stuck_thrust_N = 0.0;
  double thrust_factor = 1.0;  // degraded: the commanded thrust scaled, in (0, 1]
};

struct HardwareFaults {
  GunFault gun;
  std::vector<PotentiometerFault> potentiometer;  // per main tether (empty: none)
  std::vector<ThrusterFault> thruster;            // per Remote Unit (empty: none)
};

}  // namespace ves
