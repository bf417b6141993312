// scene_probe: a minimal late-joining viewer for the system tests of sim_node.
//
//   scene_probe --domain N --partition P [--key K] [--timeout S]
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
#include <string>

#include "dds_convert.hpp"
#include "dds_node.hpp"
#include "vesvisionPubSubTypes.h"

namespace {

using ves::dds::Clock;
using ves::dds::Millis;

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
    else
      return fail("usage: scene_probe --domain N --partition P [--key K] [--timeout S]");
  }
  const auto t0 = Clock::now();
  const auto deadline =
      t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  ves::dds::Participant participant(cfg);
  ves::dds::Reader<ves::idl::Scene, ves::idl::ScenePubSubType> scenes(
      participant, ves::dds::kSceneTopic, "ves_scene_reader");
  ves::dds::Reader<ves::idl::Event, ves::idl::EventPubSubType> events(
      participant, ves::dds::kEventsTopic, "ves_events_reader");
  ves::dds::Writer<ves::idl::UserRequest, ves::idl::UserRequestPubSubType> requests(
      participant, ves::dds::kUserRequestsTopic, "ves_user_requests_writer");

  ves::idl::Scene sample;
  bool got = false;
  while (!got && Clock::now() < deadline) {
    scenes.wait_event(Millis(50));
    got = scenes.take(sample);
  }
  if (!got) return fail("no Scene sample within the timeout");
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
    // Send the key until sim_node reports it in an Event (the first may precede the match).
    ves::UserRequestData r;
    r.key = key;
    r.source = "scene_probe";
    bool answered = false;
    auto next_send = Clock::now();
    while (!answered && Clock::now() < deadline) {
      if (Clock::now() >= next_send && requests.matched() > 0) {
        ves::idl::UserRequest out = ves::dds::to_idl(r);
        requests.write(out);
        next_send = Clock::now() + Millis(2000);
      }
      events.wait_event(Millis(50));
      ves::idl::Event e;
      while (events.take(e)) {
        const ves::EventData ev = ves::dds::from_idl(e);
        if ((ev.kind == "key_handled" || ev.kind == "key_unhandled") && ev.text == key) {
          std::printf("scene_probe: sim_node handled the key: %s: %s\n", ev.kind.c_str(),
                      ev.text.c_str());
          answered = true;
        }
      }
    }
    if (!answered) return fail("the key request was not handled by sim_node");
  }
  return 0;
}
