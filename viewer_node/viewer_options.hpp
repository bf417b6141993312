// Command line of viewer_node (docs/viewer.md). Pure parsing: bad input -> std::invalid_argument
// naming the option, the value and why.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "dds_node.hpp"

namespace ves::viewer {

enum class ExitWhen { kStart, kScene, kLost };

// Where frames go when the Scene asks for record_frames and no --record-frames DIR was given
// (relative to the viewer's working directory).
inline constexpr const char* kDefaultRecordDir = "frames";

struct ViewerOptions {
  bool help = false;
  dds::DdsConfig dds;  // --domain_id, --partition, --dds_profile, --qos_file, --security
  std::string demo;    // "", "rig" or "lua": draw a built-in scene without DDS
  // Seed Table 1 options that the Scene also carries; std::nullopt: not given, so the Scene's
  // value decides (option_override.hpp).
  std::optional<bool> fog;            // --fog (true) / --no-fog (false)
  std::optional<bool> record_frames;  // --record-frames DIR (true) / --no-record-frames (false)
  std::string record_dir = kDefaultRecordDir;  // frames go to DIR/frame_NNNNNN.<format>
  std::string record_format = "png";           // png | ppm
  std::string screenshot;                      // last frame to this file (.png/.ppm) at exit
  long exit_after_frames = -1;  // exit after N frames once exit_when holds; -1: never
  ExitWhen exit_when = ExitWhen::kScene;
  double timeout_s = 0;  // > 0: give up after this long (exit code 3)
  int width = 1024, height = 768;
  double fps = 30;               // frame-rate cap; 0: as fast as possible
  bool redraw_always = false;    // true: draw every frame; false: only when something changed
  double lost_after_s = 3;       // no Scene for this long -> "Simulation lost"
  bool show_help = false;        // start with the help overlay on
  bool stats = false;            // print frame statistics at exit
  double camera_distance_m = 0;  // > 0: overrides rcamera / the fit
  double panel_half_span_s = 0;  // > 0: fixed half-width of the history panels
  std::string press_keys;        // keys "pressed" one per frame after the first Scene (tests)
};

// Parses argv[1..argc-1]. Throws std::invalid_argument("viewer_node: --fps: 'abc' is not a
// number") and the like.
ViewerOptions parse_viewer_options(const std::vector<std::string>& args);
std::string viewer_usage();

}  // namespace ves::viewer
