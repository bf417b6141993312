// FlightBridge implementation (flight_bridge.hpp).
#include "flight_bridge.hpp"

#include <algorithm>

#include "dds_convert.hpp"
#include "vesvisionPubSubTypes.h"

namespace ves::dds {

namespace {
constexpr Millis kWaitSlice(50);     // longest single WaitSet wait, so stop() is seen quickly
constexpr Millis kRecentData(1500);  // see sim_bridge.cpp
}  // namespace

struct FlightBridge::Endpoints {
  explicit Endpoints(const DdsConfig& config)
      : participant(config),
        actuators(participant, kActuatorsTopic, "ves_actuators_writer"),
        status_writer(participant, kStatusTopic, "ves_status_writer"),
        sensors(participant, kSensorsTopic, "ves_sensors_reader"),
        limits(participant, kLimitsTopic, "ves_limits_reader"),
        status_reader(participant, kStatusTopic, "ves_status_reader") {}
  Participant participant;
  Writer<idl::Actuators, idl::ActuatorsPubSubType> actuators;
  Writer<idl::Status, idl::StatusPubSubType> status_writer;
  Reader<idl::Sensors, idl::SensorsPubSubType> sensors;
  Reader<idl::HardwareLimits, idl::HardwareLimitsPubSubType> limits;
  Reader<idl::Status, idl::StatusPubSubType> status_reader;
  idl::Sensors sensors_sample;  // reused buffer
};

FlightBridge::FlightBridge(const DdsConfig& config) : ep_(std::make_unique<Endpoints>(config)) {}

FlightBridge::~FlightBridge() = default;

void FlightBridge::forget_sim() {
  const DdsConfig config = ep_->participant.config();
  ep_.reset();  // leave the domain first: the new participant must not inherit anything
  ep_ = std::make_unique<Endpoints>(config);
  sim_seen_ = false;
  finished_ = false;
}

const DdsConfig& FlightBridge::config() const {
  return ep_->participant.config();
}

bool FlightBridge::take_limits(HardwareLimitsData& out) {
  idl::HardwareLimits sample;
  bool got = false;
  while (ep_->limits.take(sample)) {
    out = from_idl(sample);
    got = true;
  }
  return got;
}

bool FlightBridge::poll_sensors(SensorsData& out) {
  bool got = false;
  while (ep_->sensors.take(ep_->sensors_sample)) got = true;  // keep the newest
  if (got) {
    out = from_idl(ep_->sensors_sample);
    sim_seen_ = true;
  }
  return got;
}

FlightBridge::WaitResult FlightBridge::wait_sensors(Millis timeout, SensorsData& out) {
  const auto deadline = Clock::now() + timeout;
  auto& reader = ep_->sensors;
  for (;;) {
    if (poll_sensors(out)) return WaitResult::kReceived;
    if (stop_.load()) return WaitResult::kStopped;
    if (reader.writer_alive(kRecentData)) {
      sim_seen_ = true;
    } else if (sim_seen_) {
      return WaitResult::kSimLost;
    }
    const auto now = Clock::now();
    if (now >= deadline) return WaitResult::kTimeout;
    const auto left = std::chrono::duration_cast<Millis>(deadline - now) + Millis(1);
    reader.wait_event(std::min(kWaitSlice, left));
  }
}

void FlightBridge::publish_actuators(const ActuatorsData& actuators) {
  auto sample = to_idl(actuators);
  ep_->actuators.write(sample);
}

void FlightBridge::publish_status(const StatusData& status) {
  auto sample = to_idl(status);
  if (sample.role().empty()) sample.role("flight");
  ep_->status_writer.write(sample);
}

bool FlightBridge::flush(Millis timeout) {
  return ep_->actuators.wait_acknowledged(timeout);
}

bool FlightBridge::sim_alive() {
  const bool alive = ep_->sensors.writer_alive(kRecentData);
  if (alive) sim_seen_ = true;
  return alive;
}

void FlightBridge::poll_status() {
  idl::Status sample;
  while (ep_->status_reader.take(sample))
    if (sample.role() == "sim" && sample.state() == "finished") finished_ = true;
}

bool FlightBridge::sim_finished() {
  poll_status();
  return finished_;
}

}  // namespace ves::dds
