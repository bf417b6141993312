// scene_probe: a minimal late-joining viewer for the system tests of sim_node.
//
//   scene_probe --domain N --partition P [--key K] [--timeout S] [--security DIR]
//
// Joins the domain (typically after sim_node has been running for a while), waits for the first
// Scene sample and checks that this one sample already holds the current state and the history
// the viewer's panels need (tethers, Remote Units, solar wind and thrust history). With --key it
// then sends one UserRequest and waits for sim_node's Events answer (the key became key
// handling). Prints the time to the first sample; exit code 0 when every check passed.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>

#include "probe_link.hpp"

namespace {

using ves::dds::Clock;

int fail(const char* what) {
  std::fprintf(stderr, "scene_probe: FAIL: %s\n", what);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  ves::dds::DdsConfig cfg;
  cfg.node_name = "scene_probe";
  std::string key;
  double timeout_s = 10;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string a = argv[i];
    if (a == "--domain")
      cfg.domain_id = std::atoi(argv[i + 1]);
    else if (a == "--partition")
      cfg.partition = argv[i + 1];
    else if (a == "--key")
      key = argv[i + 1];
    else if (a == "--timeout")
      timeout_s = std::atof(argv[i + 1]);
    else if (a == "--security")
      cfg.security_dir = argv[i + 1];
    else
      return fail(
          "usage: scene_probe --domain N --partition P [--key K] [--timeout S] [--security DIR]");
  }
  const auto t0 = Clock::now();
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  std::unique_ptr<ves::test::ProbeLink> probe_link;
  try {
    probe_link = std::make_unique<ves::test::ProbeLink>(cfg);
  } catch (const std::exception& e) {  // e.g. secure mode refusing this role an endpoint
    return fail(e.what());
  }
  ves::test::ProbeLink& link = *probe_link;
  ves::idl::Scene sample;
  if (!link.next_scene(deadline, sample)) return fail("no Scene sample within the timeout");
  const double first_ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  const ves::SceneData scene = ves::dds::from_idl(sample);
  std::printf(
      "scene_probe: first Scene after %.0f ms: t = %g s, %zu tethers, %zu solar wind and "
      "%zu thrust history samples\n",
      first_ms, scene.time_s, scene.tethers.size(), scene.solar_wind_history.size(),
      scene.thrust_history.size());
  if (scene.tethers.empty() || scene.remote_units_m.size() != scene.tethers.size())
    return fail("the first Scene has no rig");
  if (scene.solar_wind_history.size() < 2) return fail("the first Scene has no solar wind history");
  if (scene.thrust_history.size() < 2) return fail("the first Scene has no thrust history");
  if (!(scene.thrust_history.front().time_s < scene.thrust_history.back().time_s))
    return fail("the thrust history is not a time series");

  if (!key.empty()) {
    const ves::EventData ev = link.send_key(key, "scene_probe", deadline);
    if (ev.kind.empty()) return fail("the key request was not handled by sim_node");
    std::printf("scene_probe: sim_node handled the key: %s: %s\n", ev.kind.c_str(),
                ev.text.c_str());
  }
  return 0;
}
