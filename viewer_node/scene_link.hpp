// The viewer's DDS side: subscribes to ves/scene (best effort, newest only: the sim never waits
// for a viewer), ves/events (the sim's answers to keys) and publishes ves/user_requests.
// Non-blocking; the GLUT loop polls it once per frame.
//
// Late join: every Scene sample carries the full history windows, so the first sample a new
// viewer receives (one decimation period after matching) restores the whole screen.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dds_node.hpp"
#include "viewer_model.hpp"

namespace ves::viewer {

// Answer of the sim to a key (Event kind "key_handled" / "key_unhandled", text = the key).
struct KeyAnswer {
  std::string key;
  bool handled = false;
};
inline constexpr const char* kEventKeyHandled = "key_handled";
inline constexpr const char* kEventKeyUnhandled = "key_unhandled";

// Converts one received idl Scene into the viewer's snapshot (declared here, defined with the
// generated types in scene_link.cpp).
class SceneLink {
 public:
  // Throws like ves::dds::Participant (bad domain, unknown profile, no DDS).
  explicit SceneLink(const dds::DdsConfig& config);
  ~SceneLink();
  SceneLink(const SceneLink&) = delete;
  SceneLink& operator=(const SceneLink&) = delete;

  // The newest Scene received since the last call (older ones in between are skipped).
  bool poll_scene(SceneSnapshot& out);
  // Answers to keys received since the last call.
  std::vector<KeyAnswer> poll_key_answers();
  // Scene writers (sims) currently matched.
  int scene_writers_matched();
  // Publishes a UserRequest for `key` (reliable; the sim reads it between steps).
  void send_key(const std::string& key, double sim_time_s);

 private:
  struct Endpoints;
  std::unique_ptr<Endpoints> ep_;
  std::string source_;
};

}  // namespace ves::viewer
