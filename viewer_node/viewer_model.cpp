// The viewer's scene model (see viewer_model.hpp).
#include "viewer_model.hpp"

#include "io/key_bindings.hpp"
#include "option_override.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ves::viewer {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRotateStep_deg = 5.0;  // one arrow-key press
constexpr double kZoomStep = 1.25;       // one +/- press
constexpr double kFitFactor = 3.2;       // fitted camera distance / rig radius (the rig
                                         // fits the 40 deg view's height)

bool finite3(const Vec3d& v) {
  return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]);
}
double norm3(const Vec3d& v) {
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

int count_nonfinite(const Vec3d& v) {
  return (std::isfinite(v[0]) ? 0 : 1) + (std::isfinite(v[1]) ? 0 : 1) +
         (std::isfinite(v[2]) ? 0 : 1);
}
int count_nonfinite(const std::vector<Polyline>& lines) {
  int n = 0;
  for (const auto& line : lines)
    for (const auto& p : line) n += count_nonfinite(p);
  return n;
}

// Largest finite |p| over every drawn position of the scene [m].
double scene_radius(const SceneData& s) {
  double r = 0;
  auto take = [&r](const Vec3d& p) {
    if (finite3(p)) r = std::max(r, norm3(p));
  };
  for (const auto* lines : {&s.tethers, &s.auxtethers, &s.extratethers})
    for (const auto& line : *lines)
      for (const auto& p : line) take(p);
  for (const auto& p : s.remote_units_m) take(p);
  take(s.spacecraft_m);
  for (const auto& b : s.bodies) {
    if (!finite3(b.position_m)) continue;
    const double extent = finite3(b.size_m) ? 0.5 * norm3(b.size_m) : 0.0;
    r = std::max(r, norm3(b.position_m) + extent);
  }
  return std::max(r, 1.0);
}

bool is_printable(unsigned char key) {
  return key >= 32 && key < 127;
}

}  // namespace

// ---- Camera ----------------------------------------------------------------------------------

void Camera::rotate(double d_azimuth_deg, double d_elevation_deg) {
  if (!std::isfinite(d_azimuth_deg) || !std::isfinite(d_elevation_deg)) return;
  azimuth_deg = std::fmod(azimuth_deg + d_azimuth_deg, 360.0);
  if (azimuth_deg < 0) azimuth_deg += 360.0;
  elevation_deg = std::clamp(elevation_deg + d_elevation_deg, -89.0, 89.0);
}

void Camera::zoom(double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  distance_m = std::clamp(distance_m * factor, kMinDistance_m, kMaxDistance_m);
}

Vec3d Camera::eye_m() const {
  const double az = azimuth_deg * kPi / 180.0;
  const double el = elevation_deg * kPi / 180.0;
  return {distance_m * std::cos(el) * std::cos(az), distance_m * std::cos(el) * std::sin(az),
          distance_m * std::sin(el)};
}

// ---- HistoryBuffer ---------------------------------------------------------------------------

template <class Sample>
int HistoryBuffer<Sample>::merge(const std::vector<Sample>& incoming) {
  int dropped = 0;
  std::vector<Sample> fresh;
  fresh.reserve(incoming.size());
  for (const auto& s : incoming) {
    if (std::isfinite(s.time_s))
      fresh.push_back(s);
    else
      ++dropped;
  }
  if (fresh.empty()) return dropped;
  auto by_time = [](const Sample& a, const Sample& b) { return a.time_s < b.time_s; };
  std::stable_sort(fresh.begin(), fresh.end(), by_time);
  // Merge: for equal times the incoming (newer) copy wins; within `fresh` the last one wins.
  std::vector<Sample> merged;
  merged.reserve(samples_.size() + fresh.size());
  std::size_t i = 0, j = 0;
  while (i < samples_.size() || j < fresh.size()) {
    if (j == fresh.size() || (i < samples_.size() && samples_[i].time_s < fresh[j].time_s)) {
      merged.push_back(samples_[i++]);
    } else {
      while (i < samples_.size() && samples_[i].time_s == fresh[j].time_s) ++i;  // replaced
      while (j + 1 < fresh.size() && fresh[j + 1].time_s == fresh[j].time_s) ++j;
      merged.push_back(fresh[j++]);
    }
  }
  samples_.swap(merged);
  return dropped;
}

template <class Sample>
void HistoryBuffer<Sample>::trim_before(double t_s) {
  auto first_kept = std::lower_bound(samples_.begin(), samples_.end(), t_s,
                                     [](const Sample& s, double t) { return s.time_s < t; });
  samples_.erase(samples_.begin(), first_kept);
}

template <class Sample>
double HistoryBuffer<Sample>::max_distance_from(double now_s) const {
  if (samples_.empty()) return 0;
  return std::max(std::abs(samples_.front().time_s - now_s),
                  std::abs(samples_.back().time_s - now_s));
}

template class HistoryBuffer<SolarWindSampleData>;
template class HistoryBuffer<ThrustSampleData>;

// ---- key bindings ----------------------------------------------------------------------------

namespace {

// The viewer's meaning of a binding of scope kViewer.
LocalAction local_action(io::KeyAction action) {
  switch (action) {
    case io::KeyAction::kToggleHelp:
      return LocalAction::kToggleHelp;
    case io::KeyAction::kRotateLeft:
      return LocalAction::kRotateLeft;
    case io::KeyAction::kRotateRight:
      return LocalAction::kRotateRight;
    case io::KeyAction::kRotateUp:
      return LocalAction::kRotateUp;
    case io::KeyAction::kRotateDown:
      return LocalAction::kRotateDown;
    case io::KeyAction::kZoomIn:
      return LocalAction::kZoomIn;
    case io::KeyAction::kZoomOut:
      return LocalAction::kZoomOut;
    case io::KeyAction::kResetView:
      return LocalAction::kResetCamera;
    case io::KeyAction::kToggleFog:
      return LocalAction::kToggleFog;
    case io::KeyAction::kQuitViewer:
      return LocalAction::kQuit;
    default:
      return LocalAction::kNone;  // kSim actions mean nothing to the viewer
  }
}

}  // namespace

std::vector<HelpLine> help_lines() {
  std::vector<HelpLine> lines;
  for (const auto& b : io::key_bindings()) {
    const bool to_sim = b.scope == io::KeyScope::kSim;
    auto same = std::find_if(lines.begin(), lines.end(), [&](const HelpLine& l) {
      return l.description == b.description && l.sent_to_sim == to_sim;
    });
    if (same != lines.end())
      same->keys += " / " + std::string(b.key);
    else
      lines.push_back({std::string(b.key), std::string(b.description), to_sim});
  }
  lines.push_back({"mouse", "left drag: rotate;  right drag or wheel: zoom", false});
  lines.push_back({"other keys", "sent to the sim (Lua models: vesKeypressHandler first)", true});
  return lines;
}

KeyRoute route_key(unsigned char key, ModelKind kind) {
  KeyRoute route;
  if (key != 27 && !is_printable(key)) return route;  // control characters: ignored
  const std::string name = key == 27 ? std::string("Esc") : std::string(1, static_cast<char>(key));
  const io::KeyBinding* b = io::find_key_binding(name);
  const bool viewer_scope = b != nullptr && b->scope == io::KeyScope::kViewer;
  const LocalAction meaning = viewer_scope ? local_action(b->action) : LocalAction::kNone;
  // Help and Esc always work at once, even with no sim (and are never sent).
  if (meaning == LocalAction::kToggleHelp || name == "Esc") {
    route.local = meaning;
    return route;
  }
  if (kind == ModelKind::kBodies) {
    // seed Table 4: vesKeypressHandler takes precedence over the default key bindings.
    route.send_to_sim = true;
    route.deferred = meaning;
    return route;
  }
  if (viewer_scope) {
    route.local = meaning;
  } else {
    route.send_to_sim = true;  // kSim bindings and unbound keys: the sim decides
  }
  return route;
}

LocalAction route_special_key(SpecialKey key) {
  const char* name = "";
  switch (key) {
    case SpecialKey::kLeft:
      name = "Left";
      break;
    case SpecialKey::kRight:
      name = "Right";
      break;
    case SpecialKey::kUp:
      name = "Up";
      break;
    case SpecialKey::kDown:
      name = "Down";
      break;
    case SpecialKey::kPageUp:
      name = "PageUp";
      break;
    case SpecialKey::kPageDown:
      name = "PageDown";
      break;
  }
  const io::KeyBinding* b = io::find_key_binding(name);
  return b != nullptr && b->scope == io::KeyScope::kViewer ? local_action(b->action)
                                                           : LocalAction::kNone;
}

// ---- ViewerModel -----------------------------------------------------------------------------

ViewerModel::ViewerModel(const ModelConfig& config)
    : config_(config),
      show_help_(config.show_help),
      fog_(effective_option(config.fog, SceneData{}.fog)) {
  if (config_.camera_distance_m > 0) camera_.distance_m = config_.camera_distance_m;
}

int count_invalid_values(const SceneData& s) {
  int n = count_nonfinite(s.tethers) + count_nonfinite(s.auxtethers) +
          count_nonfinite(s.extratethers) + count_nonfinite(s.spacecraft_m) +
          count_nonfinite(s.wind_direction) + count_nonfinite(s.delta_v_m_s);
  for (const auto& p : s.remote_units_m) n += count_nonfinite(p);
  for (const double v : s.potdrops_V) n += std::isfinite(v) ? 0 : 1;
  for (const auto& b : s.bodies) n += count_nonfinite(b.position_m) + count_nonfinite(b.size_m);
  for (const double v : {s.time_s, s.spin_period_s, s.gun_voltage_V}) n += std::isfinite(v) ? 0 : 1;
  return n;
}

void ViewerModel::on_scene(const SceneSnapshot& scene, double wall_s) {
  scene_ = scene;
  has_scene_ = true;
  ++scenes_received_;
  last_scene_wall_s_ = wall_s;
  kind_ = scene.data.bodies.empty() ? ModelKind::kStringRig : ModelKind::kBodies;
  invalid_values_ = count_invalid_values(scene.data);
  scene_radius_m_ = scene_radius(scene.data);
  // A given --fog/--no-fog fixed fog_ at the start (key f may have toggled it since).
  if (!config_.fog && last_scene_fog_ != scene.data.fog) fog_ = scene.data.fog;
  last_scene_fog_ = scene.data.fog;

  dropped_history_ += solar_wind_.merge(scene.data.solar_wind_history);
  dropped_history_ += thrust_.merge(scene.data.thrust_history);
  const double now = scene.data.time_s;
  if (std::isfinite(now)) {
    // The panels' half-width grows to cover what the sim sends; older samples are forgotten.
    // (from what this Scene carries, not from the older samples kept in the buffers).
    for (const auto& x : scene.data.solar_wind_history)
      if (std::isfinite(x.time_s))
        data_half_span_s_ = std::max(data_half_span_s_, std::abs(x.time_s - now));
    for (const auto& x : scene.data.thrust_history)
      if (std::isfinite(x.time_s))
        data_half_span_s_ = std::max(data_half_span_s_, std::abs(x.time_s - now));
    const double keep_s = config_.history_keep_factor * panel_half_span_s();
    solar_wind_.trim_before(now - keep_s);
    thrust_.trim_before(now - keep_s);
  }
  if (!camera_fitted_) {
    reset_camera();
    camera_fitted_ = true;
  }
}

bool ViewerModel::record_frames() const {
  return effective_option(config_.record_frames, scene_.data.record_frames);
}

void ViewerModel::on_writers_matched(int matched, double wall_s) {
  (void)wall_s;
  matched_ = matched;
  if (matched > 0) ever_matched_ = true;
}

void ViewerModel::on_key_answer(const std::string& key, bool handled, double wall_s) {
  (void)wall_s;
  for (auto it = pending_.begin(); it != pending_.end(); ++it) {
    if (it->key != key) continue;
    if (!handled) {
      apply(it->action);
      deferred_applied_ += key;
    }
    pending_.erase(it);
    return;
  }
}

void ViewerModel::tick(double wall_s) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (wall_s - it->sent_wall_s >= config_.key_answer_timeout_s) {
      apply(it->action);  // no answer (an old sim or none): the default meaning applies
      deferred_applied_ += it->key;
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
}

std::string ViewerModel::press_key(unsigned char key, double wall_s) {
  const KeyRoute route = route_key(key, kind_);
  apply(route.local);
  if (!route.send_to_sim) return "";
  const std::string text(1, static_cast<char>(key));
  if (route.deferred != LocalAction::kNone) {
    if (link_state(wall_s) == LinkState::kLive)
      pending_.push_back({text, route.deferred, wall_s});
    else
      apply(route.deferred);  // nobody to ask: the default meaning applies at once
  }
  return text;
}

void ViewerModel::press_special_key(SpecialKey key) {
  apply(route_special_key(key));
}

void ViewerModel::apply(LocalAction action) {
  switch (action) {
    case LocalAction::kNone:
      break;
    case LocalAction::kToggleHelp:
      show_help_ = !show_help_;
      break;
    case LocalAction::kQuit:
      quit_ = true;
      break;
    case LocalAction::kToggleFog:
      fog_ = !fog_;
      break;
    case LocalAction::kResetCamera:
      reset_camera();
      break;
    case LocalAction::kZoomIn:
      camera_.zoom(1.0 / kZoomStep);
      break;
    case LocalAction::kZoomOut:
      camera_.zoom(kZoomStep);
      break;
    case LocalAction::kRotateLeft:
      camera_.rotate(-kRotateStep_deg, 0);
      break;
    case LocalAction::kRotateRight:
      camera_.rotate(kRotateStep_deg, 0);
      break;
    case LocalAction::kRotateUp:
      camera_.rotate(0, kRotateStep_deg);
      break;
    case LocalAction::kRotateDown:
      camera_.rotate(0, -kRotateStep_deg);
      break;
  }
}

void ViewerModel::reset_camera() {
  const Camera defaults;
  camera_.azimuth_deg = defaults.azimuth_deg;
  camera_.elevation_deg = defaults.elevation_deg;
  double distance = kFitFactor * scene_radius_m_;
  if (config_.camera_distance_m > 0)
    distance = config_.camera_distance_m;
  else if (std::isfinite(scene_.rcamera_m) && scene_.rcamera_m > 0)
    distance = scene_.rcamera_m;
  camera_.distance_m = std::clamp(distance, Camera::kMinDistance_m, Camera::kMaxDistance_m);
}

double ViewerModel::panel_half_span_s() const {
  if (config_.fixed_panel_half_span_s > 0) return config_.fixed_panel_half_span_s;
  return nice_half_span_s(data_half_span_s_);
}

std::string ViewerModel::window_title() const {
  return scene_.window_title.empty() ? std::string(kDefaultWindowTitle) : scene_.window_title;
}

LinkState ViewerModel::link_state(double wall_s) const {
  if (!has_scene_) return LinkState::kWaiting;
  if (ever_matched_ && matched_ == 0) return LinkState::kLost;
  if (wall_s - last_scene_wall_s_ > config_.lost_after_s) return LinkState::kLost;
  return LinkState::kLive;
}

std::string ViewerModel::status_text(double wall_s) const {
  char buf[256];
  switch (link_state(wall_s)) {
    case LinkState::kWaiting:
      return "Waiting for a simulation (Scene) on DDS ...";
    case LinkState::kLost:
      if (ever_matched_ && matched_ == 0)
        std::snprintf(buf, sizeof buf,
                      "Simulation lost: it left the DDS domain (last t = %.1f s). Showing the "
                      "last picture.",
                      scene_.data.time_s);
      else
        std::snprintf(buf, sizeof buf,
                      "Simulation lost: no Scene for %.0f s (last t = %.1f s). Showing the last "
                      "picture.",
                      wall_s - last_scene_wall_s_, scene_.data.time_s);
      return buf;
    case LinkState::kLive:
      break;
  }
  if (invalid_values_ > 0) {
    std::snprintf(buf, sizeof buf, "Scene has %d invalid (non-finite) values: not drawn",
                  invalid_values_);
    return buf;
  }
  return "";
}

double nice_half_span_s(double needed_s) {
  static const double steps[] = {60,     120,    300,    600,     1200,   1800,
                                 3600,   7200,   10800,  21600,   43200,  86400,
                                 172800, 432000, 864000, 1728000, 2592000};
  if (!(needed_s > 0) || !std::isfinite(needed_s)) return steps[0];
  for (const double s : steps)
    if (s >= needed_s * (1 - 1e-9)) return s;
  return steps[sizeof steps / sizeof steps[0] - 1];
}

}  // namespace ves::viewer
