#include "lua_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <thread>

#include "environment/solar_wind.hpp"
#include "sim_bridge.hpp"

namespace ves::app {
namespace {

using WallClock = std::chrono::steady_clock;

double seconds_since(WallClock::time_point t0) {
  return std::chrono::duration<double>(WallClock::now() - t0).count();
}

// sim_node options a Lua run takes (the rest go to lua::parse_run_options): pacing and DDS,
// and the solar wind that vesGetSolarWind samples.
const char* const kSessionOptionNames[] = {"pacing",
                                           "speed",
                                           "publish_scene",
                                           "scene_rate",
                                           "domain_id",
                                           "partition",
                                           "dds_profile",
                                           "qos_file",
                                           "realsw",
                                           "yyyymmdd",
                                           "hhmm",
                                           "nSW",
                                           "vSW",
                                           "r_AU",
                                           "SWangle",
                                           "omni_dir",
                                           "fill_missing_years",
                                           "seed"};

bool is_session_option(const std::string& name) {
  for (const char* n : kSessionOptionNames)
    if (name == n) return true;
  return false;
}

Vec3d to_array(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

// The pacing and DDS side of one run, driven by ModelRunner's tick hook.
class LuaSession {
 public:
  LuaSession(const LuaSessionOptions& o, lua::ModelRunner& runner) : o_(o), runner_(runner) {
    if (o_.scene_enabled()) {
      dds::DdsConfig cfg;
      cfg.domain_id = o_.domain_id;
      cfg.partition = o_.partition;
      cfg.profile = o_.dds_profile;
      cfg.qos_file = o_.qos_file;
      cfg.node_name = "sim_node";
      bridge_ = std::make_unique<dds::SimBridge>(cfg);
      StatusData st;
      st.node = "sim_node";
      st.state = "running";
      bridge_->publish_status(st);
      std::cout << "sim_node: Lua model, publishing Scene for viewers on domain " << o_.domain_id
                << ", partition '" << o_.partition << "'" << std::endl;
    }
    if (o_.pacing == "realtime")
      std::cout << "sim_node: Lua model, realtime pacing at speed " << o_.speed << std::endl;
    scene_interval_s_ = o_.scene_rate > 0 ? 1.0 / o_.scene_rate : -1.0;
  }

  // ModelRunner's tick hook: keys, pacing, Scene.
  void on_tick() {
    const double t = runner_.engine().time();
    if (!started_) {
      started_ = true;
      wall0_ = WallClock::now();
      t_start_s_ = t;
    }
    take_keys();
    if (o_.pacing == "realtime") {
      // Absolute schedule: tick at t is due at t0 + (t - t_start) / speed.
      const double due_s = (t - t_start_s_) / o_.speed;
      while (lua::ModelRunner::pending_signal() == 0 && !runner_.stop_requested()) {
        const double left_s = due_s - seconds_since(wall0_);
        if (left_s <= 0) break;
        // Sleep in slices so viewers' keys are answered and Scene flows during long steps.
        std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left_s, 0.02)));
        take_keys();
        maybe_publish_scene();
      }
      const double late_s = seconds_since(wall0_) - due_s;
      lateness_s_.push_back(late_s);
      if (late_s > runner_.engine().params().dt_s / o_.speed) ++overruns_;
    }
    maybe_publish_scene();
    last_tick_wall_s_ = seconds_since(wall0_);
  }

  // After run(): the last Scene, Status "finished" and the pacing summary.
  void finish(int status) {
    const double wall_s = last_tick_wall_s_;  // first to last tick (no load, dump, close)
    if (bridge_) {
      publish_scene_now();
      StatusData st;
      st.node = "sim_node";
      st.state = "finished";
      st.time_s = runner_.engine().time();
      bridge_->publish_status(st);
      // A moment for the best-effort samples to leave before the participant goes.
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    const double sim_s = runner_.engine().time() - t_start_s_;
    std::printf(
        "sim_node: Lua model run ended (status %d): %.6g s simulated in %.2f s wall (%.3gx)\n",
        status, sim_s, wall_s, sim_s / std::max(wall_s, 1e-9));
    if (bridge_)
      std::printf("  Scene samples %llu, keys from viewers %llu (handled %llu)\n",
                  static_cast<unsigned long long>(scenes_), static_cast<unsigned long long>(keys_),
                  static_cast<unsigned long long>(keys_handled_));
    if (!lateness_s_.empty()) {
      std::vector<double> s = lateness_s_;
      std::sort(s.begin(), s.end());
      std::printf(
          "  realtime pacing: lateness median %.3f ms, p99 %.3f ms, last tick (drift) %.3f ms, "
          "overruns %llu\n",
          1e3 * s[s.size() / 2], 1e3 * s[std::min(s.size() - 1, s.size() * 99 / 100)],
          1e3 * lateness_s_.back(), static_cast<unsigned long long>(overruns_));
    }
    std::fflush(stdout);
  }

 private:
  // Every UserRequest since the last call: the key to the model, the answer to the viewers.
  void take_keys() {
    if (!bridge_) return;
    for (const UserRequestData& r : bridge_->take_user_requests()) {
      if (r.key.empty()) continue;
      const bool handled = runner_.handle_key(r.key);
      ++keys_;
      if (handled) ++keys_handled_;
      EventData e;
      e.time_s = runner_.engine().time();
      e.kind = handled ? "key_handled" : "key_unhandled";
      e.text = r.key;
      bridge_->publish_event(e);
    }
  }

  void maybe_publish_scene() {
    if (!bridge_ || scene_interval_s_ <= 0) return;
    const double now_s = seconds_since(wall0_);
    if (now_s - last_scene_wall_s_ < scene_interval_s_) return;
    last_scene_wall_s_ = now_s;
    publish_scene_now();
  }

  void publish_scene_now() {
    bridge_->publish_scene(lua_model_scene(runner_));
    ++scenes_;
    StatusData st;
    st.node = "sim_node";
    st.state = "running";
    st.time_s = runner_.engine().time();
    st.rate = (st.time_s - t_start_s_) / std::max(1e-9, seconds_since(wall0_));
    st.overruns = overruns_;
    bridge_->publish_status(st);
  }

  LuaSessionOptions o_;
  lua::ModelRunner& runner_;
  std::unique_ptr<dds::SimBridge> bridge_;
  bool started_ = false;
  WallClock::time_point wall0_ = WallClock::now();
  double t_start_s_ = 0;
  double scene_interval_s_ = -1;
  double last_scene_wall_s_ = -1e9;
  double last_tick_wall_s_ = 0;     // wall time of the last tick since the first [s]
  std::vector<double> lateness_s_;  // realtime: wall lateness of each tick against schedule [s]
  std::uint64_t overruns_ = 0;      // ticks that started more than one dt/speed late
  std::uint64_t scenes_ = 0, keys_ = 0, keys_handled_ = 0;
};

}  // namespace

LuaSessionOptions split_session_options(int argc, char** argv, std::vector<std::string>* rest) {
  io::Options checked;  // typed parse and the registry's rule for each value
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--", 0) != 0) {
      rest->push_back(a);
      continue;
    }
    const std::size_t eq = a.find('=');
    const std::string name = a.substr(2, eq == std::string::npos ? std::string::npos : eq - 2);
    if (!is_session_option(name)) {
      rest->push_back(a);
      continue;
    }
    std::string value;
    if (eq != std::string::npos) {
      value = a.substr(eq + 1);
    } else if (i + 1 < argc) {
      value = argv[++i];
    } else {
      throw io::OptionError("option '" + name + "' (command line) needs a value");
    }
    checked.set(name, value, "command line");
  }
  LuaSessionOptions o;
  o.pacing = checked.get<std::string>("pacing");
  o.speed = checked.get<double>("speed");
  o.publish_scene = checked.get<std::string>("publish_scene");
  o.scene_rate = checked.get<double>("scene_rate");
  o.domain_id = checked.get<int>("domain_id");
  o.partition = checked.get<std::string>("partition");
  o.dds_profile = checked.get<std::string>("dds_profile");
  o.qos_file = checked.get<std::string>("qos_file");
  // vesGetSolarWind: the constant nominal wind unless --realsw true (OMNI data) is given.
  o.solar_wind.realsw = checked.is_default("realsw") ? false : checked.get<bool>("realsw");
  o.solar_wind.yyyymmdd = checked.get<int>("yyyymmdd");
  o.solar_wind.hhmm = checked.get<int>("hhmm");
  o.solar_wind.nSW_m3 = checked.get<double>("nSW");
  o.solar_wind.vSW_m_s = checked.get<double>("vSW");
  o.solar_wind.r_AU = checked.get<double>("r_AU");
  o.solar_wind.swangle_deg = checked.get<double>("SWangle");
  o.solar_wind.omni_dir = checked.get<std::string>("omni_dir");
  o.solar_wind.fill_missing_years = checked.get<bool>("fill_missing_years");
  o.solar_wind.seed = static_cast<std::uint64_t>(checked.get<std::int64_t>("seed")) + 1;
  if (o.pacing == "lockstep")
    throw io::OptionError(
        "option 'pacing' = 'lockstep' (command line): a bodies-engine Lua model has no flight "
        "algorithm to wait for; use --pacing realtime (with --speed) or free "
        "(docs/lua_api.md, 'Running under sim_node')");
  return o;
}

std::string lua_session_usage() {
  return "Pacing and viewers (as for the string engine, docs/sim_node.md):\n"
         "  --pacing realtime|free  realtime: t_wall = t0 + t_sim / speed (absolute schedule);\n"
         "                          free (default): as fast as possible. No lockstep: a Lua\n"
         "                          model has no flight algorithm.\n"
         "  --speed S               simulated seconds per wall second (default 1)\n"
         "  --realsw true           vesGetSolarWind from OMNI data (with --yyyymmdd, --hhmm,\n"
         "                          --omni_dir); default: constant --nSW, --vSW (and --r_AU,\n"
         "                          --SWangle) as for the string engine\n"
         "  --publish_scene auto|true|false   Scene for viewer_node, keys from viewers\n"
         "                          (auto: with realtime pacing only)\n"
         "  --scene_rate R          Scene samples per wall second (default 10)\n"
         "  --domain_id N  --partition P  --dds_profile X  --qos_file F   the DDS domain of\n"
         "                          the run\n";
}

SceneData lua_model_scene(lua::ModelRunner& runner) {
  BodiesEngine& eng = runner.engine();
  const lua::ModelContext& ctx = runner.context();
  SceneData sc;
  sc.tick = eng.steps_done();
  sc.time_s = eng.time();
  const ModelSnapshot snap = eng.model().snapshot();
  sc.bodies.reserve(snap.bodies.size());
  for (const BodyRecord& rec : snap.bodies) {
    BodyHandle h;
    h.id = rec.id;
    const BodyData d = eng.body_data(h);
    SceneBodyData b;
    b.type = body_type_name(rec.type);
    b.position_m = to_array(d.r_m);
    if (rec.type == BodyType::kBox)
      b.size_m = to_array(rec.boxsize_m);
    else if (rec.type == BodyType::kCylinder)
      b.size_m = {rec.radius_m, rec.height_m, 0.0};
    b.colour_rgb = to_array(rec.colour);
    b.attitude_q = {d.qs, d.qx, d.qy, d.qz};
    sc.bodies.push_back(b);
  }
  sc.delta_v_m_s = to_array(eng.delta_v());
  sc.info = ctx.info_string;
  sc.window_title = ctx.window_title;
  sc.rcamera_m = eng.params().rcamera_m;
  if (ctx.solar_wind) {
    const Vec3 v =
        ctx.solar_wind->sample(eng.params().solarwind_startepoch + eng.time()).velocity_m_s;
    if (v.norm() > 0) sc.wind_direction = to_array(v.normalized());
  }
  return sc;
}

int run_lua_main(int argc, char** argv) {
  const char* program = argc > 0 ? argv[0] : "sim_node";
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << lua::model_usage(program) << lua_session_usage();
      return lua::kRunOk;
    }
  std::vector<std::string> rest;
  LuaSessionOptions session;
  try {
    session = split_session_options(argc - 1, argv + 1, &rest);
  } catch (const io::OptionError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return lua::kRunUsageError;
  }
  std::vector<char*> rest_argv;
  for (std::string& s : rest) rest_argv.push_back(s.data());
  lua::RunOptions options;
  std::string error;
  if (!lua::parse_run_options(static_cast<int>(rest_argv.size()), rest_argv.data(), &options,
                              &error)) {
    std::cerr << program << ": " << error << "\n"
              << lua::model_usage(program) << lua_session_usage();
    return lua::kRunUsageError;
  }
  try {
    lua::ModelRunner runner(std::cerr);
    runner.context().solar_wind = make_solar_wind(session.solar_wind);
    if (!session.needed()) return runner.run(options);
    LuaSession s(session, runner);
    runner.set_tick_hook([&s](lua::ModelRunner&) { s.on_tick(); });
    const int status = runner.run(options);
    s.finish(status);
    return status;
  } catch (const std::exception& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return lua::kRunScriptError;
  }
}

}  // namespace ves::app
