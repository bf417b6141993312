// The key bindings of vesvision: the ONE table of what each key a person presses in the viewer
// means, shared by viewer_node (help overlay, view control) and sim_node (user requests), and
// used by event scripts (`key d`, docs/event_scripts.md).
//
// Flow of a key (issue 7; seed Table 4): the viewer sends every key to the sim as a UserRequest.
// For a bodies-engine (Lua) model the sim first calls the script's vesKeypressHandler(key, t);
// only when that returns false does the key take its default meaning from this table. Keys of
// scope kSim change the flight algorithm's requests (seed Table 2: damping_mode_requested(),
// turning_mode_requested(), inclined_thrust_maximisation_mode_requested(), tether0_cut());
// keys of scope kViewer only change the local view and mean nothing to the sim.
//
// Keys are strings: one character for printable keys ("d", "X", "+"), or a name for the keys
// GLUT reports as special keys: "Left", "Right", "Up", "Down", "PageUp", "PageDown", "Esc".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ves::io {

// What a key does.
enum class KeyAction {
  // --- scope kSim: requests for the flight algorithm (and the tether-0 fault) ---------------
  kToggleDamping,         // toggle "potential damping mode" (damping_mode_requested)
  kTurningPlusX,          // turning mode +1: X-directed spin-plane turning
  kTurningMinusX,         // turning mode -1: reverse X-directed
  kTurningPlusY,          // turning mode +2: Y-directed
  kTurningMinusY,         // turning mode -2: reverse Y-directed
  kTurningOff,            // turning mode 0: no turning
  kToggleInclinedThrust,  // toggle "inclined thrust maximisation mode"
  kCutTether0,            // fault: sever tether 0 at its root (tether0_cut() becomes 1)
  // --- scope kViewer: the local view only ---------------------------------------------------
  kToggleHelp,  // show/hide the help texts (the rest of the screen is dimmed)
  kRotateLeft,  // rotate the camera about the vertical axis
  kRotateRight,
  kRotateUp,  // tilt the camera
  kRotateDown,
  kZoomIn,  // move the camera closer (rcamera smaller)
  kZoomOut,
  kResetView,   // camera back to its initial direction and rcamera
  kToggleFog,   // the fog option
  kQuitViewer,  // close this viewer window; the simulation goes on
};

enum class KeyScope {
  kSim,     // sent to the sim, where it becomes a request (after vesKeypressHandler)
  kViewer,  // handled by the viewer itself
};

struct KeyBinding {
  std::string_view key;  // "d", "X", "Left", ...
  KeyAction action;
  KeyScope scope;
  std::string_view description;  // one line for the help texts
};

// Every binding, in the order the help texts list them. Keys are unique.
const std::vector<KeyBinding>& key_bindings();

// The binding of `key`, or nullptr if the key has no default meaning.
const KeyBinding* find_key_binding(std::string_view key);

// The help texts: a heading line per scope, then one line per binding ("  d       toggle ...").
std::vector<std::string> key_help_lines();

// The user requests the flight algorithm reads (seed Table 2), as the sim holds them. Viewer
// keys and event scripts change them; the sim copies them into every Sensors sample.
struct UserRequestState {
  bool damping_mode = false;                  // damping_mode_requested()
  std::int32_t turning_mode = 0;              // turning_mode_requested(): -2, -1, 0, +1, +2
  bool inclined_thrust_maximisation = false;  // inclined_thrust_maximisation_mode_requested()
  bool tether0_cut = false;                   // tether0_cut(); once set it stays set
  bool operator==(const UserRequestState& o) const {
    return damping_mode == o.damping_mode && turning_mode == o.turning_mode &&
           inclined_thrust_maximisation == o.inclined_thrust_maximisation &&
           tether0_cut == o.tether0_cut;
  }
  bool operator!=(const UserRequestState& o) const { return !(*this == o); }
};

// Applies the default (sim) meaning of `key` to `state`. Returns the binding used, or nullptr
// when the key has no sim meaning (unbound, or a kViewer key); `state` is then unchanged.
// kCutTether0 sets tether0_cut; the caller must also cut tether 0 in the physics.
const KeyBinding* apply_key(std::string_view key, UserRequestState& state);

}  // namespace ves::io
