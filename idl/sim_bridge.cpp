// SimBridge implementation (sim_bridge.hpp).
#include "sim_bridge.hpp"

#include <sched.h>

#include <algorithm>

#include "dds_convert.hpp"
#include "vesvisionPubSubTypes.h"

namespace ves::dds {

namespace {
constexpr Millis kWaitSlice(50);  // longest single WaitSet wait, so stop() is seen quickly
// Data this recent proves a writer alive before its first liveliness assertion arrives
// (slightly above the 1 s liveliness lease of vesvision_qos.xml).
constexpr Millis kRecentData(1500);
}  // namespace

struct SimBridge::Endpoints {
  explicit Endpoints(const DdsConfig& config)
      : participant(config),
        sensors(participant, kSensorsTopic, "ves_sensors_writer"),
        limits(participant, kLimitsTopic, "ves_limits_writer"),
        scene(participant, kSceneTopic, "ves_scene_writer"),
        events(participant, kEventsTopic, "ves_events_writer"),
        status(participant, kStatusTopic, "ves_status_writer"),
        actuators(participant, kActuatorsTopic, "ves_actuators_reader"),
        user_requests(participant, kUserRequestsTopic, "ves_user_requests_reader") {}
  Participant participant;
  Writer<idl::Sensors, idl::SensorsPubSubType> sensors;
  Writer<idl::HardwareLimits, idl::HardwareLimitsPubSubType> limits;
  Writer<idl::Scene, idl::ScenePubSubType> scene;
  Writer<idl::Event, idl::EventPubSubType> events;
  Writer<idl::Status, idl::StatusPubSubType> status;
  Reader<idl::Actuators, idl::ActuatorsPubSubType> actuators;
  Reader<idl::UserRequest, idl::UserRequestPubSubType> user_requests;
  idl::Actuators actuators_sample;  // reused buffer
};

SimBridge::SimBridge(const DdsConfig& config)
    : ep_(std::make_unique<Endpoints>(config)), run_id_(make_run_id()) {}

SimBridge::~SimBridge() = default;

const DdsConfig& SimBridge::config() const {
  return ep_->participant.config();
}

void SimBridge::publish_limits(const HardwareLimitsData& limits) {
  limits_ = limits;
  limits_.run_id = run_id_;  // the flight node starts (or restores) its algorithm per run
  have_limits_ = true;
  auto sample = to_idl(limits_);
  ep_->limits.write(sample);
}

void SimBridge::republish_limits_on_new_reader() {
  // Transient-local delivery alone proved unreliable for a reader that matched while the
  // machine was loaded (seen once in ~20 parallel runs): re-send the limits whenever a new
  // HardwareLimits reader has matched (counting that reader, not the Sensors one: a flight
  // node's endpoints match one by one). A repeated, identical sample is harmless.
  const int matched = ep_->limits.matched();
  if (have_limits_ && matched > limits_readers_seen_) {
    auto sample = to_idl(limits_);
    ep_->limits.write(sample);
  }
  limits_readers_seen_ = matched;
}

void SimBridge::publish_sensors(const SensorsData& sensors) {
  republish_limits_on_new_reader();
  auto sample = to_idl(sensors);
  sample.run_id(run_id_);
  ep_->sensors.write(sample);
}

bool SimBridge::take_actuators() {
  WriterGuid writer{};
  if (!ep_->actuators.take(ep_->actuators_sample, &writer)) return false;
  ++actuators_by_writer_[writer];
  return true;
}

std::map<std::string, std::uint64_t> SimBridge::actuators_by_writer() const {
  std::map<std::string, std::uint64_t> out;
  for (const auto& [writer, count] : actuators_by_writer_) out[to_hex(writer)] = count;
  return out;
}

bool SimBridge::take_answer(std::uint64_t tick, ActuatorsData& out) {
  while (take_actuators()) {
    const auto& s = ep_->actuators_sample;
    if (s.run_id() == run_id_ && s.tick() == tick) {
      out = from_idl(s);
      return true;
    }
    ++discarded_;
  }
  return false;
}

SimBridge::WaitResult SimBridge::wait_actuators(std::uint64_t tick, Millis timeout,
                                                ActuatorsData& out, Millis lost_grace) {
  const auto start = Clock::now();
  const auto deadline = start + timeout;
  auto no_flight_since = Clock::time_point::max();
  auto& reader = ep_->actuators;
  for (const auto poll_end = start + poll_before_block_; Clock::now() < poll_end;) {
    if (take_answer(tick, out)) return WaitResult::kReceived;
    if (stop_.load()) return WaitResult::kStopped;
    sched_yield();
  }
  for (;;) {
    // Drain first: data may already be waiting (no missed wake-ups).
    if (take_answer(tick, out)) return WaitResult::kReceived;
    if (stop_.load()) return WaitResult::kStopped;
    republish_limits_on_new_reader();
    const auto now = Clock::now();
    if (now >= deadline) return WaitResult::kTimeout;
    if (!reader.writer_alive(kRecentData)) {
      if (no_flight_since == Clock::time_point::max()) no_flight_since = now;
      if (now - no_flight_since >= lost_grace) return WaitResult::kFlightLost;
    } else {
      no_flight_since = Clock::time_point::max();
    }
    const auto left = std::chrono::duration_cast<Millis>(deadline - now) + Millis(1);
    reader.wait_event(std::min(kWaitSlice, left));
  }
}

bool SimBridge::poll_actuators(ActuatorsData& out) {
  bool got = false;
  std::uint64_t best_tick = 0;
  while (take_actuators()) {
    const auto& s = ep_->actuators_sample;
    if (s.run_id() != run_id_ || (got && s.tick() < best_tick)) {
      ++discarded_;
      continue;
    }
    out = from_idl(s);
    best_tick = s.tick();
    got = true;
  }
  return got;
}

bool SimBridge::wait_for_flight_node(Millis timeout) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    if (flight_node_alive() && ep_->sensors.matched() > 0) return true;
    if (stop_.load()) return false;
    const auto now = Clock::now();
    if (now >= deadline) return false;
    const auto left = std::chrono::duration_cast<Millis>(deadline - now) + Millis(1);
    ep_->actuators.wait_event(std::min(kWaitSlice, left));
  }
}

bool SimBridge::flight_node_alive() {
  return ep_->actuators.writer_alive(kRecentData);
}
int SimBridge::flight_nodes_matched() {
  return ep_->actuators.matched();
}
int SimBridge::flight_node_losses() {
  return ep_->actuators.lost_total();
}
int SimBridge::sensors_readers_matched() {
  return ep_->sensors.matched();
}
int SimBridge::scene_readers_matched() {
  return ep_->scene.matched();
}

void SimBridge::publish_scene(const SceneData& scene) {
  auto sample = to_idl(scene);
  ep_->scene.write(sample);
}

void SimBridge::publish_event(const EventData& event) {
  auto sample = to_idl(event);
  ep_->events.write(sample);
}

void SimBridge::publish_status(const StatusData& status) {
  auto sample = to_idl(status);
  if (sample.role().empty()) sample.role("sim");
  ep_->status.write(sample);
}

std::vector<UserRequestData> SimBridge::take_user_requests() {
  std::vector<UserRequestData> out;
  idl::UserRequest sample;
  while (ep_->user_requests.take(sample)) out.push_back(from_idl(sample));
  return out;
}

}  // namespace ves::dds
