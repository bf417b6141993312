// Command line of viewer_node (see viewer_options.hpp).
#include "viewer_options.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "dds_command_line.hpp"

namespace ves::viewer {

namespace {

[[noreturn]] void bad(const std::string& option, const std::string& value, const std::string& why) {
  throw std::invalid_argument("viewer_node: " + option + ": '" + value + "' " + why);
}

double to_double(const std::string& option, const std::string& value, double lo, double hi) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end == nullptr || *end != '\0' || !std::isfinite(v))
    bad(option, value, "is not a number");
  if (v < lo || v > hi)
    bad(option, value, "is outside " + std::to_string(lo) + " .. " + std::to_string(hi));
  return v;
}

long to_long(const std::string& option, const std::string& value, long lo, long hi) {
  char* end = nullptr;
  const long v = std::strtol(value.c_str(), &end, 10);
  if (value.empty() || end == nullptr || *end != '\0') bad(option, value, "is not an integer");
  if (v < lo || v > hi)
    bad(option, value, "is outside " + std::to_string(lo) + " .. " + std::to_string(hi));
  return v;
}

}  // namespace

std::string viewer_usage() {
  return "usage: viewer_node [options]\n"
         "The remote 3-D viewer of vesvision: subscribes to the Scene topic of a sim_node on the\n"
         "DDS domain, draws the rig and the VESVISION heads-up display, sends key presses to the\n"
         "sim as UserRequests. Attach and detach at any time; the sim never waits for it.\n"
         "  --help                 this text\n" +
         dds::dds_options_usage() +
         "  --demo rig|lua         draw a built-in demo scene (70-tether rig or a 12-tether Lua\n"
         "                         model) without DDS\n"
         "  --fog | --no-fog       depth fog in the 3-D view (Table 1 fog; key f). Without\n"
         "                         either, the sim's fog option (in the Scene) decides\n"
         "  --record-frames DIR    record_frames: write every drawn frame to\n"
         "                         DIR/frame_NNNNNN.png (numbered from 1)\n"
         "  --no-record-frames     never record. Without either, the sim's record_frames\n"
         "                         option (in the Scene) decides; its frames go to ./" +
         std::string(kDefaultRecordDir) +
         "/\n"
         "  --record-format png|ppm  file format of the recorded frames (default png)\n"
         "  --screenshot FILE      write the last drawn frame to FILE (.png or .ppm) at exit\n"
         "  --exit-after N         exit after N frames drawn once --exit-when holds\n"
         "  --exit-when start|scene|lost  (default scene: the first Scene arrived; lost: the\n"
         "                         sim disappeared)\n"
         "  --timeout S            give up after S wall seconds (exit code 3); 0 = never\n"
         "  --size WxH             window size in pixels (default 1024x768)\n"
         "  --fps F                frame-rate cap (default 30); 0 = as fast as possible\n"
         "  --redraw changes|always  draw only when something changed (a Scene, a key,\n"
         "                         input; default) or every frame (benchmarks)\n"
         "  --lost-after S         no Scene for S seconds -> 'Simulation lost' (default 3)\n"
         "  --camera-distance M    initial camera distance [m] (default: rcamera, else fit)\n"
         "  --panel-span S         half-width of the history panels [s] (default: fit data)\n"
         "  --show-help            start with the help overlay on (key H toggles it)\n"
         "  --press-keys KEYS      press these keys, one per frame, after the first Scene\n"
         "  --stats                print frames, frame rate and CPU share at exit\n"
         "Exit codes: 0 ok, 2 bad command line, 3 --timeout passed, 4 DDS or display error.\n";
}

ViewerOptions parse_viewer_options(const std::vector<std::string>& args) {
  ViewerOptions o;
  o.dds.node_name = "viewer_node";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= args.size())
        throw std::invalid_argument("viewer_node: " + a + " needs a value (see --help)");
      return args[++i];
    };
    try {
      if (dds::take_dds_option(args, i, o.dds)) continue;
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("viewer_node: ") + e.what());
    }
    if (a == "--help" || a == "-h") {
      o.help = true;
    } else if (a == "--demo") {
      o.demo = value();
      if (o.demo != "rig" && o.demo != "lua") bad(a, o.demo, "is not rig or lua");
    } else if (a == "--fog") {
      o.fog = true;
    } else if (a == "--no-fog") {
      o.fog = false;
    } else if (a == "--record-frames") {
      o.record_dir = value();
      if (o.record_dir.empty()) bad(a, "", "must name a directory");
      o.record_frames = true;
    } else if (a == "--no-record-frames") {
      o.record_frames = false;
    } else if (a == "--record-format") {
      o.record_format = value();
      if (o.record_format != "png" && o.record_format != "ppm")
        bad(a, o.record_format, "is not png or ppm");
    } else if (a == "--screenshot") {
      o.screenshot = value();
      const auto dot = o.screenshot.rfind('.');
      const std::string ext = dot == std::string::npos ? "" : o.screenshot.substr(dot);
      if (ext != ".png" && ext != ".ppm") bad(a, o.screenshot, "does not end in .png or .ppm");
    } else if (a == "--exit-after") {
      o.exit_after_frames = to_long(a, value(), 1, 1000000000L);
    } else if (a == "--exit-when") {
      const std::string v = value();
      if (v == "start")
        o.exit_when = ExitWhen::kStart;
      else if (v == "scene")
        o.exit_when = ExitWhen::kScene;
      else if (v == "lost")
        o.exit_when = ExitWhen::kLost;
      else
        bad(a, v, "is not start, scene or lost");
    } else if (a == "--timeout") {
      o.timeout_s = to_double(a, value(), 0, 1e6);
    } else if (a == "--size") {
      const std::string v = value();
      const auto x = v.find('x');
      if (x == std::string::npos) bad(a, v, "is not WIDTHxHEIGHT");
      o.width = static_cast<int>(to_long(a, v.substr(0, x), 64, 8192));
      o.height = static_cast<int>(to_long(a, v.substr(x + 1), 64, 8192));
    } else if (a == "--fps") {
      o.fps = to_double(a, value(), 0, 1000);
    } else if (a == "--redraw") {
      const std::string v = value();
      if (v != "changes" && v != "always") bad(a, v, "is not changes or always");
      o.redraw_always = v == "always";
    } else if (a == "--lost-after") {
      o.lost_after_s = to_double(a, value(), 0.1, 1e6);
    } else if (a == "--camera-distance") {
      o.camera_distance_m = to_double(a, value(), 1e-2, 1e12);
    } else if (a == "--panel-span") {
      o.panel_half_span_s = to_double(a, value(), 1, 1e9);
    } else if (a == "--show-help") {
      o.show_help = true;
    } else if (a == "--press-keys") {
      o.press_keys = value();
    } else if (a == "--stats") {
      o.stats = true;
    } else {
      throw std::invalid_argument("viewer_node: unknown option '" + a + "' (see --help)");
    }
  }
  return o;
}

}  // namespace ves::viewer
