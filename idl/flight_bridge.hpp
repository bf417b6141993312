// FlightBridge: the flight node's side of the co-simulation (used by flight_node).
//
// Receives HardwareLimits and Sensors, publishes Actuators and Status, and tells whether the
// sim is alive (liveliness of its Sensors writer) or announced that it finished.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>

#include "dds_node.hpp"
#include "messages.hpp"

namespace ves::dds {

class FlightBridge {
 public:
  enum class WaitResult {
    kReceived,  // a new Sensors sample
    kTimeout,   // nothing within the timeout
    kSimLost,   // the sim was alive and is not any more (killed or exited)
    kStopped,   // stop() was called
  };

  explicit FlightBridge(const DdsConfig& config);
  ~FlightBridge();
  FlightBridge(const FlightBridge&) = delete;
  FlightBridge& operator=(const FlightBridge&) = delete;

  const DdsConfig& config() const;

  // The newest HardwareLimits received since the last call (true), if any. Throws
  // std::invalid_argument for a sample whose restore_flight_state is over 16 MiB
  // (kMaxFlightStateBytes): refused, not copied.
  bool take_limits(HardwareLimitsData& out);
  // Waits for the next Sensors sample. If several are waiting (a late joiner gets the
  // transient-local history), only the newest is returned: the older ones are stale.
  WaitResult wait_sensors(Millis timeout, SensorsData& out);
  // Real time: the newest Sensors received since the last call (true), if any.
  bool poll_sensors(SensorsData& out);
  void publish_actuators(const ActuatorsData& actuators);
  void publish_status(const StatusData& status);  // role "flight" is filled in if empty
  // Waits until every matched sim acknowledged the published Actuators (call before exiting).
  bool flush(Millis timeout);

  bool sim_alive();                            // the Sensors writer of a sim is matched and alive
  bool sim_seen() const { return sim_seen_; }  // a sim was alive at some point
  bool sim_finished();                         // a sim published Status state "finished"
  // After a loss: wait for a new sim with a fresh participant and fresh endpoints. The old
  // participant still holds the dead sim's proxies (matched until its 5 s lease ends) and
  // transport state (the new sim may reuse the dead one's shared-memory ports), and with it the
  // new sim's first Sensors sample was sometimes never delivered (issue 6). Throws like the
  // constructor.
  void forget_sim();

  void stop() { stop_.store(true); }
  std::atomic<bool>& request_stop_flag() { return stop_; }

 private:
  void poll_status();
  struct Endpoints;
  std::unique_ptr<Endpoints> ep_;
  std::atomic<bool> stop_{false};
  bool sim_seen_ = false;
  bool finished_ = false;
};

}  // namespace ves::dds
