// The viewer's DDS side (see scene_link.hpp).
#include "scene_link.hpp"

#include <unistd.h>

#include "dds_convert.hpp"
#include "vesvisionPubSubTypes.h"

namespace ves::viewer {

struct SceneLink::Endpoints {
  explicit Endpoints(const dds::DdsConfig& config)
      : participant(config),
        scene(participant, dds::kSceneTopic, "ves_scene_reader"),
        events(participant, dds::kEventsTopic, "ves_events_reader"),
        requests(participant, dds::kUserRequestsTopic, "ves_user_requests_writer") {}
  dds::Participant participant;
  dds::Reader<idl::Scene, idl::ScenePubSubType> scene;
  dds::Reader<idl::Event, idl::EventPubSubType> events;
  dds::Writer<idl::UserRequest, idl::UserRequestPubSubType> requests;
  idl::Scene sample;  // reused: a 70-tether Scene is ~60 kB
};

SceneLink::SceneLink(const dds::DdsConfig& config) : ep_(std::make_unique<Endpoints>(config)) {
  char host[128] = "host";
  gethostname(host, sizeof host - 1);
  source_ = "viewer_node@" + std::string(host) + ":" + std::to_string(::getpid());
}

SceneLink::~SceneLink() = default;

bool SceneLink::poll_scene(SceneSnapshot& out) {
  bool got = false;
  while (ep_->scene.take(ep_->sample)) got = true;  // keep only the newest
  if (!got) return false;
  out.data = dds::from_idl(ep_->sample);
  out.window_title = ep_->sample.window_title();
  out.rcamera_m = ep_->sample.rcamera_m();
  out.solar_wind_epoch_s = ep_->sample.solar_wind_epoch_s();
  return true;
}

std::vector<KeyAnswer> SceneLink::poll_key_answers() {
  std::vector<KeyAnswer> out;
  idl::Event event;
  while (ep_->events.take(event)) {
    if (event.kind() == kEventKeyHandled)
      out.push_back({event.text(), true});
    else if (event.kind() == kEventKeyUnhandled)
      out.push_back({event.text(), false});
  }
  return out;
}

int SceneLink::scene_writers_matched() {
  return ep_->scene.matched();
}

void SceneLink::send_key(const std::string& key, double sim_time_s) {
  idl::UserRequest request;
  request.key(key);
  request.time_s(sim_time_s);
  request.source(source_);
  ep_->requests.write(request);
}

}  // namespace ves::viewer
