// The DDS side shared by the system tests' stand-in viewers (scene_probe, lua_scene_probe):
// subscribe to Scene and Events, write UserRequests, wait for the first Scene, and send a key
// until sim_node answers it with a key_handled / key_unhandled Event.
#pragma once

#include <chrono>
#include <string>

#include "dds_convert.hpp"
#include "dds_node.hpp"
#include "vesvisionPubSubTypes.h"

namespace ves::test {

class ProbeLink {
 public:
  explicit ProbeLink(const dds::DdsConfig& cfg)
      : participant_(cfg),
        scenes_(participant_, dds::kSceneTopic, "ves_scene_reader"),
        events_(participant_, dds::kEventsTopic, "ves_events_reader"),
        requests_(participant_, dds::kUserRequestsTopic, "ves_user_requests_writer") {}

  // The next Scene sample before `deadline` (false: none came).
  bool next_scene(dds::Clock::time_point deadline, idl::Scene& out) {
    while (dds::Clock::now() < deadline) {
      scenes_.wait_event(dds::Millis(50));
      if (scenes_.take(out)) return true;
    }
    return false;
  }

  // Sends `key` (again every 2 s: the first may precede the match) until sim_node answers it;
  // returns the answer's Event ("" kind: no answer before `deadline`).
  EventData send_key(const std::string& key, const std::string& source,
                     dds::Clock::time_point deadline) {
    UserRequestData r;
    r.key = key;
    r.source = source;
    auto next_send = dds::Clock::now();
    while (dds::Clock::now() < deadline) {
      if (dds::Clock::now() >= next_send && requests_.matched() > 0) {
        idl::UserRequest out = dds::to_idl(r);
        requests_.write(out);
        next_send = dds::Clock::now() + dds::Millis(2000);
      }
      events_.wait_event(dds::Millis(50));
      idl::Event e;
      while (events_.take(e)) {
        EventData ev = dds::from_idl(e);
        if ((ev.kind == "key_handled" || ev.kind == "key_unhandled") && ev.text == key) return ev;
      }
    }
    return {};
  }

 private:
  dds::Participant participant_;
  dds::Reader<idl::Scene, idl::ScenePubSubType> scenes_;
  dds::Reader<idl::Event, idl::EventPubSubType> events_;
  dds::Writer<idl::UserRequest, idl::UserRequestPubSubType> requests_;
};

}  // namespace ves::test
