// fake_scene_pub: a stand-in sim_node for the viewer tests. It publishes the demo Scenes of
// viewer_node/demo_scene.hpp on ves/scene (best effort, like the sim) at a fixed wall rate,
// reads UserRequests and answers each key with an Event (kind key_handled / key_unhandled,
// text = the key), as the sim does after asking the Lua script's vesKeypressHandler.
//
//   --domain N --partition P    DDS (as the viewer)
//   --scene rig|lua|nan         70-tether rig, 12-tether Lua model, or the rig with NaN values
//   --rate HZ                   Scene samples per wall second (default 10)
//   --duration S                exit cleanly after S wall seconds (default: until SIGINT/TERM)
//   --sim-speed X               sim seconds per wall second (default 60 rig, 1 lua)
//   --handle-keys KEYS          keys the fake "script"/sim uses (default "dxXyY0ik")
//   --incremental               send only history samples newer than the last Scene
//   --record-frames on|off      the Scene's record_frames (the sim option; default off)
//   --fog on|off                the Scene's fog (the sim option; default on)
//   --info TEXT                 the Scene's info string instead of the demo's
// Prints "request KEY" for every UserRequest, and at exit "published N" and the mean/max time of
// one Scene write (what publishing costs the sim, with and without viewers attached).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>
#include <thread>

#include "dds_convert.hpp"
#include "dds_node.hpp"
#include "demo_scene.hpp"
#include "scene_link.hpp"
#include "vesvisionPubSubTypes.h"

namespace {

volatile std::sig_atomic_t g_stop = 0;
void on_signal(int) {
  g_stop = 1;
}

int usage(const char* why) {
  std::fprintf(stderr, "fake_scene_pub: %s\n", why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  ves::dds::DdsConfig config;
  config.node_name = "fake_scene_pub";
  std::string scene = "rig";
  double rate_hz = 10, duration_s = 0, sim_speed = -1;
  std::string handled_keys = "dxXyY0ik";
  bool incremental = false;
  const ves::SceneData defaults;
  bool record_frames = defaults.record_frames, fog = defaults.fog;
  std::optional<std::string> info;  // --info
  auto on_off = [](const std::string& v, bool& out) {
    if (v != "on" && v != "off") return false;
    out = v == "on";
    return true;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--domain" && has_value)
      config.domain_id = std::atoi(argv[++i]);
    else if (a == "--partition" && has_value)
      config.partition = argv[++i];
    else if (a == "--scene" && has_value)
      scene = argv[++i];
    else if (a == "--rate" && has_value)
      rate_hz = std::atof(argv[++i]);
    else if (a == "--duration" && has_value)
      duration_s = std::atof(argv[++i]);
    else if (a == "--sim-speed" && has_value)
      sim_speed = std::atof(argv[++i]);
    else if (a == "--handle-keys" && has_value)
      handled_keys = argv[++i];
    else if (a == "--incremental")
      incremental = true;
    else if (a == "--record-frames" && has_value && on_off(argv[i + 1], record_frames))
      ++i;
    else if (a == "--info" && has_value)
      info = argv[++i];
    else if (a == "--fog" && has_value && on_off(argv[i + 1], fog))
      ++i;
    else
      return usage(("unknown or incomplete option '" + a + "'").c_str());
  }
  if (scene != "rig" && scene != "lua" && scene != "nan") return usage("--scene: rig, lua or nan");
  if (!(rate_hz > 0)) return usage("--rate must be > 0");
  if (sim_speed < 0) sim_speed = scene == "lua" ? 1.0 : 60.0;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);

  ves::dds::Participant participant(config);
  ves::dds::Writer<ves::idl::Scene, ves::idl::ScenePubSubType> scene_writer(
      participant, ves::dds::kSceneTopic, "ves_scene_writer");
  ves::dds::Writer<ves::idl::Event, ves::idl::EventPubSubType> event_writer(
      participant, ves::dds::kEventsTopic, "ves_events_writer");
  ves::dds::Reader<ves::idl::UserRequest, ves::idl::UserRequestPubSubType> requests(
      participant, ves::dds::kUserRequestsTopic, "ves_user_requests_reader");

  const auto start = std::chrono::steady_clock::now();
  const auto period = std::chrono::duration<double>(1.0 / rate_hz);
  long published = 0;
  double write_us_total = 0, write_us_max = 0;  // cost of publishing for the "sim" [us]
  long matched_total = 0;
  double last_history_t = -1e300;
  std::string mode_line;  // the modes the "user" requested, shown in the info string
  for (long frame = 0; !g_stop; ++frame) {
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (duration_s > 0 && wall >= duration_s) break;

    ves::idl::UserRequest request;
    while (requests.take(request)) {
      const std::string key = request.key();
      std::printf("request %s\n", key.c_str());
      std::fflush(stdout);
      const bool handled = handled_keys.find(key) != std::string::npos;
      if (handled) mode_line += key;
      ves::idl::Event event;
      event.time_s(request.time_s());
      event.kind(handled ? ves::viewer::kEventKeyHandled : ves::viewer::kEventKeyUnhandled);
      event.text(key);
      event_writer.write(event);
    }

    const double sim_t = 3 * 3600.0 + sim_speed * wall;
    ves::viewer::RigDemoParams rig;
    rig.nan_points = scene == "nan";
    ves::viewer::SceneSnapshot snap = scene == "lua" ? ves::viewer::make_lua_scene({}, sim_t)
                                                     : ves::viewer::make_rig_scene(rig, sim_t);
    snap.data.record_frames = record_frames;
    snap.data.fog = fog;
    if (info) snap.data.info = *info;
    if (!mode_line.empty()) snap.data.info += "\nkeys used by the sim: " + mode_line;
    if (incremental) {
      auto& h = snap.data.solar_wind_history;
      std::vector<ves::SolarWindSampleData> fresh;
      for (const auto& s : h)
        if (s.time_s > last_history_t) fresh.push_back(s);
      if (!h.empty()) last_history_t = h.back().time_s;
      h.swap(fresh);
    }
    ves::idl::Scene sample = ves::dds::to_idl(snap.data);
    sample.window_title(snap.window_title);
    sample.rcamera_m(snap.rcamera_m);
    sample.solar_wind_epoch_s(snap.solar_wind_epoch_s);
    const auto w0 = std::chrono::steady_clock::now();
    scene_writer.write(sample);
    const double write_us =
        std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - w0).count();
    write_us_total += write_us;
    write_us_max = std::max(write_us_max, write_us);
    matched_total += scene_writer.matched();
    ++published;
    std::this_thread::sleep_until(start + (frame + 1) * period);
  }
  std::printf("published %ld\n", published);
  if (published > 0)
    std::printf("scene write: mean %.1f us, max %.1f us, mean matched viewers %.2f\n",
                write_us_total / static_cast<double>(published), write_us_max,
                static_cast<double>(matched_total) / static_cast<double>(published));
  return 0;
}
