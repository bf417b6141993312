#include "io/key_bindings.hpp"

#include <algorithm>

namespace ves::io {

const std::vector<KeyBinding>& key_bindings() {
  // The turning keys are x/y for the X- and Y-directed modes, shifted for the reverse ones,
  // so that the sign of the mode is the shift key (seed Table 2, turning_mode_requested()).
  static const std::vector<KeyBinding> kBindings = {
      {"d", KeyAction::kToggleDamping, KeyScope::kSim, "toggle the potential damping mode request"},
      {"x", KeyAction::kTurningPlusX, KeyScope::kSim,
       "request spin-plane turning mode +1 (X-directed)"},
      {"X", KeyAction::kTurningMinusX, KeyScope::kSim,
       "request spin-plane turning mode -1 (reverse X-directed)"},
      {"y", KeyAction::kTurningPlusY, KeyScope::kSim,
       "request spin-plane turning mode +2 (Y-directed)"},
      {"Y", KeyAction::kTurningMinusY, KeyScope::kSim,
       "request spin-plane turning mode -2 (reverse Y-directed)"},
      {"0", KeyAction::kTurningOff, KeyScope::kSim, "request no spin-plane turning (mode 0)"},
      {"i", KeyAction::kToggleInclinedThrust, KeyScope::kSim,
       "toggle the inclined thrust maximisation mode request"},
      {"C", KeyAction::kCutTether0, KeyScope::kSim,
       "fault: cut tether 0 at its root (cannot be undone)"},
      {"H", KeyAction::kToggleHelp, KeyScope::kViewer, "show or hide these help texts"},
      {"h", KeyAction::kToggleHelp, KeyScope::kViewer, "show or hide these help texts"},
      {"Left", KeyAction::kRotateLeft, KeyScope::kViewer, "rotate the view left"},
      {"Right", KeyAction::kRotateRight, KeyScope::kViewer, "rotate the view right"},
      {"Up", KeyAction::kRotateUp, KeyScope::kViewer, "tilt the view up"},
      {"Down", KeyAction::kRotateDown, KeyScope::kViewer, "tilt the view down"},
      {"+", KeyAction::kZoomIn, KeyScope::kViewer, "zoom in"},
      {"PageUp", KeyAction::kZoomIn, KeyScope::kViewer, "zoom in"},
      {"-", KeyAction::kZoomOut, KeyScope::kViewer, "zoom out"},
      {"PageDown", KeyAction::kZoomOut, KeyScope::kViewer, "zoom out"},
      {"r", KeyAction::kResetView, KeyScope::kViewer, "reset the view (direction and rcamera)"},
      {"f", KeyAction::kToggleFog, KeyScope::kViewer, "toggle fog"},
      {"q", KeyAction::kQuitViewer, KeyScope::kViewer,
       "close this viewer (the simulation goes on)"},
      {"Esc", KeyAction::kQuitViewer, KeyScope::kViewer,
       "close this viewer (the simulation goes on)"},
  };
  return kBindings;
}

const KeyBinding* find_key_binding(std::string_view key) {
  for (const KeyBinding& b : key_bindings()) {
    if (b.key == key) return &b;
  }
  return nullptr;
}

std::vector<std::string> key_help_lines() {
  std::vector<std::string> lines;
  const auto add_scope = [&lines](KeyScope scope, const char* heading) {
    lines.emplace_back(heading);
    for (const KeyBinding& b : key_bindings()) {
      if (b.scope != scope) continue;
      std::string line = "  ";
      line += b.key;
      line.resize(std::max<std::size_t>(line.size() + 1, 12), ' ');  // align descriptions
      line += b.description;
      lines.push_back(std::move(line));
    }
  };
  add_scope(KeyScope::kSim, "Requests to the flight algorithm:");
  add_scope(KeyScope::kViewer, "View:");
  return lines;
}

const KeyBinding* apply_key(std::string_view key, UserRequestState& state) {
  const KeyBinding* b = find_key_binding(key);
  if (b == nullptr || b->scope != KeyScope::kSim) return nullptr;
  switch (b->action) {
    case KeyAction::kToggleDamping:
      state.damping_mode = !state.damping_mode;
      break;
    case KeyAction::kTurningPlusX:
      state.turning_mode = +1;
      break;
    case KeyAction::kTurningMinusX:
      state.turning_mode = -1;
      break;
    case KeyAction::kTurningPlusY:
      state.turning_mode = +2;
      break;
    case KeyAction::kTurningMinusY:
      state.turning_mode = -2;
      break;
    case KeyAction::kTurningOff:
      state.turning_mode = 0;
      break;
    case KeyAction::kToggleInclinedThrust:
      state.inclined_thrust_maximisation = !state.inclined_thrust_maximisation;
      break;
    case KeyAction::kCutTether0:
      state.tether0_cut = true;
      break;
    default:  // kViewer actions were filtered out above
      return nullptr;
  }
  return b;
}

}  // namespace ves::io
