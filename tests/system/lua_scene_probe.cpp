// lua_scene_probe: a late-joining viewer stand-in for the system tests of Lua models under
// sim_node (sim_node/app/lua_session.hpp).
//
//   lua_scene_probe --domain N --partition P --title T --bodies N [--rcamera R]
//                   [--key K=handled|unhandled ...] [--info-contains S] [--timeout S]
//
// Waits for the first Scene and checks it is a bodies-engine Scene: N bodies with known types,
// finite positions, unit attitude quaternions, colours in [0, 1], the window title T and
// rcamera R. Then sends each --key as a UserRequest (resent every 2 s until answered, as the
// first may precede matching) and requires the sim's Event answer {kind key_handled |
// key_unhandled, text exactly K}, as viewer_node waits for it. With --info-contains it then
// waits for a Scene whose info string (vesSetInfoString) contains S, and checks that the
// Scene's time advanced. Exit code 0 when every check passed.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "probe_link.hpp"

namespace {

using ves::dds::Clock;

int fail(const std::string& what) {
  std::fprintf(stderr, "lua_scene_probe: FAIL: %s\n", what.c_str());
  return 1;
}

bool finite3(const ves::Vec3d& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}

}  // namespace

int main(int argc, char** argv) {
  ves::dds::DdsConfig cfg;
  cfg.node_name = "lua_scene_probe";
  std::string title, info_contains;
  long bodies = -1;
  double rcamera = -1, timeout_s = 20;
  std::vector<std::pair<std::string, bool>> keys;  // key, expected "handled"
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i], v = argv[i + 1];
    if (a == "--domain") {
      cfg.domain_id = std::atoi(v.c_str());
    } else if (a == "--partition") {
      cfg.partition = v;
    } else if (a == "--title") {
      title = v;
    } else if (a == "--bodies") {
      bodies = std::atol(v.c_str());
    } else if (a == "--rcamera") {
      rcamera = std::atof(v.c_str());
    } else if (a == "--info-contains") {
      info_contains = v;
    } else if (a == "--timeout") {
      timeout_s = std::atof(v.c_str());
    } else if (a == "--key") {
      const std::size_t eq = v.rfind('=');
      const std::string expect = eq == std::string::npos ? "" : v.substr(eq + 1);
      if (eq == 0 || (expect != "handled" && expect != "unhandled"))
        return fail("--key wants K=handled or K=unhandled, got '" + v + "'");
      keys.emplace_back(v.substr(0, eq), expect == "handled");
    } else {
      return fail("unknown option '" + a + "'");
    }
  }
  if (argc % 2 == 0) return fail("options come in pairs (--name value)");
  const auto t0 = Clock::now();
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  ves::test::ProbeLink link(cfg);
  ves::idl::Scene sample;
  if (!link.next_scene(deadline, sample)) return fail("no Scene sample within the timeout");
  const ves::SceneData first = ves::dds::from_idl(sample);
  std::printf("lua_scene_probe: first Scene after %.0f ms: t = %g s, %zu bodies, title '%s'\n",
              std::chrono::duration<double, std::milli>(Clock::now() - t0).count(), first.time_s,
              first.bodies.size(), first.window_title.c_str());
  if (bodies >= 0 && first.bodies.size() != static_cast<std::size_t>(bodies))
    return fail("expected " + std::to_string(bodies) + " bodies, got " +
                std::to_string(first.bodies.size()));
  if (!title.empty() && first.window_title != title)
    return fail("window title '" + first.window_title + "', expected '" + title + "'");
  if (rcamera >= 0 && std::abs(first.rcamera_m - rcamera) > 1e-9 * rcamera)
    return fail("rcamera " + std::to_string(first.rcamera_m) + ", expected " +
                std::to_string(rcamera));
  if (!first.tethers.empty()) return fail("a Lua model's Scene has string-engine tethers");
  for (const ves::SceneBodyData& b : first.bodies) {
    if (b.type != "box" && b.type != "cylinder" && b.type != "pointmass")
      return fail("unknown body type '" + b.type + "'");
    if (!finite3(b.position_m) || !finite3(b.size_m)) return fail("non-finite body data");
    const auto& q = b.attitude_q;
    if (std::abs(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3] - 1.0) > 1e-9)
      return fail("attitude quaternion is not a unit quaternion");
    for (double c : b.colour_rgb)
      if (!(c >= 0.0 && c <= 1.0)) return fail("colour outside [0, 1]");
    if (b.type == "box" && !(b.size_m[0] > 0 && b.size_m[1] > 0 && b.size_m[2] > 0))
      return fail("a box without its size");
  }

  for (const auto& [key, expect_handled] : keys) {
    const ves::EventData ev = link.send_key(key, "lua_scene_probe", deadline);
    if (ev.kind.empty()) return fail("no key_handled/key_unhandled answer for key '" + key + "'");
    std::printf("lua_scene_probe: key '%s' answered %s at t = %g s\n", key.c_str(), ev.kind.c_str(),
                ev.time_s);
    if ((ev.kind == "key_handled") != expect_handled)
      return fail("key '" + key + "' answered " + ev.kind + ", expected " +
                  (expect_handled ? "key_handled" : "key_unhandled"));
  }

  if (!info_contains.empty()) {
    bool seen = false;
    ves::SceneData last;
    while (!seen && link.next_scene(deadline, sample)) {
      last = ves::dds::from_idl(sample);
      seen = last.info.find(info_contains) != std::string::npos;
    }
    if (!seen) return fail("no Scene with the info string containing '" + info_contains + "'");
    std::printf("lua_scene_probe: info '%s' at t = %g s\n", last.info.c_str(), last.time_s);
    if (!(last.time_s > first.time_s)) return fail("the Scene's time did not advance");
  }
  return 0;
}
