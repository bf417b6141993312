// The rule for the seed Table 1 options that sim_node forwards to viewers through the Scene
// (record_frames, fog; docs/viewer.md "Options from the sim"): a flag given on the viewer's
// command line wins, whether it says on or off; without one, the Scene's value decides.
#pragma once

#include <optional>

namespace ves::viewer {

// `given`: the viewer's own flag (std::nullopt: not on its command line); `scene_value`: what
// the latest Scene asks for. Returns the value the viewer uses.
inline bool effective_option(const std::optional<bool>& given, bool scene_value) {
  return given.value_or(scene_value);
}

}  // namespace ves::viewer
