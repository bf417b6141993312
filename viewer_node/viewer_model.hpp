// The viewer's scene model: the latest Scene, the rolling history buffers of the HUD panels and
// the UI state (camera, help overlay, fog, pending keys, link state). Pure C++: no GL, no DDS,
// so everything the screen shows is decided here and unit-tested (tests/viewer_node).
//
// Screen contents: seed (ESAIL D51.1) section 3, text around Figures 1-2; issue 7.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "messages.hpp"

namespace ves::viewer {

inline constexpr const char* kDefaultWindowTitle = "Virtual Electric Sail";

// One Scene sample as the viewer uses it. `data` mirrors idl::Scene (idl/messages.hpp); the
// other fields are the idl::Scene members that SceneData does not carry yet.
struct SceneSnapshot {
  SceneData data;
  std::string window_title;       // vesSetWindowTitle; empty: kDefaultWindowTitle
  double rcamera_m = 0;           // initial camera distance (rcamera) [m]; <= 0: fit to the rig
  double solar_wind_epoch_s = 0;  // Unix time (UTC) of the wind data at sim time 0; 0: synthetic
};

// What kind of model the sim runs: the string engine's rig (VESVISION-v2) or a bodies-engine
// Lua model (VESVISION-v3, Scene.bodies non-empty). Decides the key routing and the scale box.
enum class ModelKind { kNone, kStringRig, kBodies };

// Orbiting camera looking at the origin (the centre of mass), +z up.
struct Camera {
  double azimuth_deg = 35;    // about +z, from +x [deg]
  double elevation_deg = 25;  // above the x-y plane [deg], kept in [-89, 89]
  double distance_m = 100;    // from the origin [m], kept in [kMinDistance_m, kMaxDistance_m]
  static constexpr double kMinDistance_m = 1e-2;
  static constexpr double kMaxDistance_m = 1e12;
  void rotate(double d_azimuth_deg, double d_elevation_deg);
  void zoom(double factor);  // distance *= factor (factor > 0)
  // Camera position in the Sun-spacecraft frame [m].
  Vec3d eye_m() const;
};

// Samples kept sorted by time, merged from every Scene (each Scene may carry the whole window or
// only the newest samples; duplicates by time are replaced by the newer copy).
template <class Sample>
class HistoryBuffer {
 public:
  // Merges `incoming` (any order); samples with a non-finite time are dropped and counted.
  // Returns the number dropped.
  int merge(const std::vector<Sample>& incoming);
  // Drops samples with time < t_s.
  void trim_before(double t_s);
  const std::vector<Sample>& samples() const { return samples_; }
  // Largest |time - now_s| over the samples (0 if empty) [s].
  double max_distance_from(double now_s) const;

 private:
  std::vector<Sample> samples_;
};

// What a local (viewer-side) key does.
enum class LocalAction {
  kNone,
  kToggleHelp,
  kQuit,
  kToggleFog,
  kResetCamera,
  kZoomIn,
  kZoomOut,
  kRotateLeft,
  kRotateRight,
  kRotateUp,
  kRotateDown,
};

// One line of the help overlay: the bindings of sim_node/io/key_bindings.hpp (the one table of
// what each key means, shared with sim_node and the event scripts), keys with the same meaning
// on one line, plus the mouse.
struct HelpLine {
  std::string keys;         // as shown, e.g. "H / h", "+ / PageUp"
  std::string description;  // what it does
  bool sent_to_sim;         // true: becomes a UserRequest (the sim decides what it means)
};
std::vector<HelpLine> help_lines();

// Special (non-character) keys the viewer knows (named as in io::key_bindings()).
enum class SpecialKey { kLeft, kRight, kUp, kDown, kPageUp, kPageDown };

// What to do with one pressed key.
struct KeyRoute {
  LocalAction local = LocalAction::kNone;  // apply now
  bool send_to_sim = false;                // publish a UserRequest with this key
  // Lua models: the local default meaning waits for the sim's answer (vesKeypressHandler takes
  // precedence, seed Table 4) and applies only if the script did not use the key.
  LocalAction deferred = LocalAction::kNone;
};
// Routing rules (docs/viewer.md), meanings from io::key_bindings(): H/h and Esc are always local
// and immediate; for the string rig the viewer-scope keys act at once and every other printable
// key goes to the sim; for a Lua model every printable key but H/h goes to the sim first and its
// viewer meaning (if any) waits for the answer.
KeyRoute route_key(unsigned char key, ModelKind kind);
LocalAction route_special_key(SpecialKey key);

enum class LinkState { kWaiting, kLive, kLost };

struct ModelConfig {
  double lost_after_s = 3.0;           // no Scene for this long (wall) -> "lost" [s]
  double key_answer_timeout_s = 1.0;   // a deferred key applies locally after this (wall) [s]
  double fixed_panel_half_span_s = 0;  // > 0: fixed half-width of the history panels [s]
  double history_keep_factor = 4.0;    // keep history back to now - factor * half span
  // The viewer's own --fog / --no-fog and --record-frames / --no-record-frames; std::nullopt:
  // not given, so the Scene's fog and record_frames decide (option_override.hpp).
  std::optional<bool> fog;
  std::optional<bool> record_frames;
  bool show_help = false;
  double camera_distance_m = 0;  // > 0 overrides rcamera / the fit
};

class ViewerModel {
 public:
  explicit ViewerModel(const ModelConfig& config = {});

  // A new Scene arrived at wall time `wall_s` [s]. Throws nothing; impossible values are kept
  // (the renderer skips non-finite points) and counted in invalid_values().
  void on_scene(const SceneSnapshot& scene, double wall_s);
  // Matched Scene writers right now (from the DDS reader) at wall time `wall_s`.
  void on_writers_matched(int matched, double wall_s);
  // The sim answered a UserRequest: the script used the key (handled) or not.
  void on_key_answer(const std::string& key, bool handled, double wall_s);
  // Time passes: applies deferred keys whose answer timed out.
  void tick(double wall_s);

  // A key was pressed at wall time `wall_s`. Applies what is local now and returns the key text
  // to send to the sim ("" for none).
  std::string press_key(unsigned char key, double wall_s);
  void press_special_key(SpecialKey key);
  // Applies one local action (also used by the mouse handlers through camera()).
  void apply(LocalAction action);

  bool has_scene() const { return has_scene_; }
  const SceneSnapshot& scene() const { return scene_; }
  ModelKind kind() const { return kind_; }
  const HistoryBuffer<SolarWindSampleData>& solar_wind() const { return solar_wind_; }
  const HistoryBuffer<ThrustSampleData>& thrust() const { return thrust_; }
  // Half-width of the rolling panels [s]: fixed, or a "nice" value covering the data seen so far
  // (never shrinks, so the scale does not jump back and forth).
  double panel_half_span_s() const;

  Camera& camera() { return camera_; }
  const Camera& camera() const { return camera_; }
  bool help_visible() const { return show_help_; }
  // Fog: the viewer's flag if given, else the Scene's fog (SceneData{}.fog before the first
  // Scene), applied at the first Scene and whenever the Scene's value changes, so a toggle with
  // key f stays until the sim asks for something else.
  bool fog() const { return fog_; }
  // Record this frame: the viewer's flag if given, else the latest Scene's record_frames.
  bool record_frames() const;
  bool quit_requested() const { return quit_; }
  std::string window_title() const;

  LinkState link_state(double wall_s) const;
  // The line shown over the 3-D view for the link state and bad input ("" when all is well).
  std::string status_text(double wall_s) const;
  // Non-finite values in the latest Scene (positions, directions, scalars) and history samples
  // dropped since the start.
  int invalid_values() const { return invalid_values_; }
  int dropped_history_samples() const { return dropped_history_; }
  // Radius of the drawn rig: the largest finite |point| of the latest Scene [m] (>= 1).
  double scene_radius_m() const { return scene_radius_m_; }
  std::uint64_t scenes_received() const { return scenes_received_; }
  int deferred_keys_pending() const { return static_cast<int>(pending_.size()); }
  // Keys whose local meaning was applied after a "not handled" answer or a timeout, in order.
  const std::string& deferred_keys_applied() const { return deferred_applied_; }

 private:
  struct PendingKey {
    std::string key;
    LocalAction action;
    double sent_wall_s;
  };
  void reset_camera();

  ModelConfig config_;
  SceneSnapshot scene_;
  bool has_scene_ = false;
  bool camera_fitted_ = false;
  ModelKind kind_ = ModelKind::kNone;
  HistoryBuffer<SolarWindSampleData> solar_wind_;
  HistoryBuffer<ThrustSampleData> thrust_;
  double data_half_span_s_ = 0;
  Camera camera_;
  bool show_help_ = false;
  bool fog_ = true;
  std::optional<bool> last_scene_fog_;  // the fog of the previous Scene (nullopt: none yet)
  bool quit_ = false;
  double last_scene_wall_s_ = 0;
  bool ever_matched_ = false;
  int matched_ = 0;
  int invalid_values_ = 0;
  int dropped_history_ = 0;
  double scene_radius_m_ = 1;
  std::uint64_t scenes_received_ = 0;
  std::vector<PendingKey> pending_;
  std::string deferred_applied_;
};

// A "nice" panel half-width >= needed_s from 1-2-5 style steps (60 s ... 30 d) [s].
double nice_half_span_s(double needed_s);
// Counts the non-finite numbers of a Scene that the renderer will skip.
int count_invalid_values(const SceneData& scene);

}  // namespace ves::viewer
