// SimBridge: the physics server's side of the co-simulation (used by sim_node/app).
//
// Lock-step: publish_sensors(Sensors{k}) then wait_actuators(k, timeout) before advancing.
// Real time: publish_sensors() every tick and poll_actuators() for the newest answer.
// The bridge stamps every Sensors and HardwareLimits sample with this run's run_id and ignores
// Actuators of other runs and of other ticks, so a restarted flight node or an old history can
// never be applied.
// It never clamps: the string engine clamps what it receives to the hardware limits.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "dds_node.hpp"
#include "messages.hpp"

namespace ves::dds {

class SimBridge {
 public:
  enum class WaitResult {
    kReceived,    // Actuators{k} arrived
    kTimeout,     // nothing for tick k within the timeout (a flight node may still be alive)
    kFlightLost,  // no live flight node (it never came, was killed or exited) and no answer
    kStopped,     // stop() was called
  };

  // Creates the participant and every endpoint of the sim. Throws like Participant.
  explicit SimBridge(const DdsConfig& config);
  ~SimBridge();
  SimBridge(const SimBridge&) = delete;
  SimBridge& operator=(const SimBridge&) = delete;

  std::uint64_t run_id() const { return run_id_; }
  const DdsConfig& config() const;

  // Hardware limits (transient-local: a flight node that joins later gets them); run_id is set
  // by the bridge. A restored run puts the flight state of its checkpoint into
  // limits.restore_flight_state: the flight node restores it instead of calling flight_init().
  void publish_limits(const HardwareLimitsData& limits);
  // Sensors{k}; the run_id is set by the bridge.
  void publish_sensors(const SensorsData& sensors);

  // Lock-step: waits until Actuators{tick} of this run arrives (true -> `out`), the timeout
  // passes, or no flight node is alive any more. Older/other answers are discarded. It first
  // polls for up to poll_before_block (set_poll_before_block), yielding the CPU between polls.
  // `lost_grace` is how long to keep waiting with no live flight node before kFlightLost
  // (covers a flight node that is starting up).
  WaitResult wait_actuators(std::uint64_t tick, Millis timeout, ActuatorsData& out,
                            Millis lost_grace = Millis(0));
  // A blocked thread whose CPU went idle takes tens of microseconds to wake on a virtual
  // machine, twice per round trip; polling (sched_yield between polls: a thread that needs
  // the CPU gets it) keeps the CPU awake for a short answer. Default 0: block at once.
  void set_poll_before_block(std::chrono::microseconds span) { poll_before_block_ = span; }
  // Real time: the newest Actuators of this run received since the last call (true), if any.
  // Both throw std::invalid_argument for an answer whose flight_state is over 16 MiB
  // (kMaxFlightStateBytes, dds_convert.hpp): refused, not copied.
  bool poll_actuators(ActuatorsData& out);

  // Blocks until a flight node's Actuators writer is matched and alive, or the timeout passes.
  bool wait_for_flight_node(Millis timeout);
  // A flight node is matched and asserting liveliness (lease 1 s, vesvision_qos.xml).
  bool flight_node_alive();
  int flight_nodes_matched();
  // Flight nodes that died or left since the start (liveliness lost or unmatched events).
  int flight_node_losses();
  // Matched readers of Sensors (a flight node has subscribed).
  int sensors_readers_matched();
  // Matched Scene readers (viewers); without one, building a Scene is wasted work.
  int scene_readers_matched();

  void publish_scene(const SceneData& scene);  // best effort; the caller decimates the rate
  void publish_event(const EventData& event);
  void publish_status(const StatusData& status);  // role "sim" is filled in if empty
  // Every UserRequest received since the last call, in arrival order.
  std::vector<UserRequestData> take_user_requests();

  // Makes a blocking wait return kStopped (safe from another thread; not from a signal handler,
  // use request_stop_flag() there).
  void stop() { stop_.store(true); }
  std::atomic<bool>& request_stop_flag() { return stop_; }
  // Actuators samples ignored because they belonged to another run or tick.
  std::uint64_t discarded_actuators() const { return discarded_; }
  // Every Actuators sample DDS delivered (before the run/tick filter), per writer GUID
  // (to_hex): in secure mode only the authorised flight node's writer may appear here.
  std::map<std::string, std::uint64_t> actuators_by_writer() const;

 private:
  void republish_limits_on_new_reader();
  struct Endpoints;
  std::unique_ptr<Endpoints> ep_;
  std::uint64_t run_id_ = 0;
  HardwareLimitsData limits_;
  bool have_limits_ = false;
  int limits_readers_seen_ = 0;  // HardwareLimits readers matched at the last check
  std::atomic<bool> stop_{false};
  std::uint64_t discarded_ = 0;
  std::map<WriterGuid, std::uint64_t> actuators_by_writer_;
  // Takes the next Actuators sample into ep_->actuators_sample, counting it per writer.
  bool take_actuators();
  std::chrono::microseconds poll_before_block_{0};
  // Takes every waiting Actuators sample: true (-> out) once the answer to `tick` is found.
  bool take_answer(std::uint64_t tick, ActuatorsData& out);
};

}  // namespace ves::dds
