// Small helpers over Fast DDS 2.9: a participant made from the vesvision XML profile, typed
// writers and readers, WaitSet-based waiting with timeouts and liveliness / matched queries.
// The two bridges (sim_bridge.hpp, flight_bridge.hpp) are built on these.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/core/status/StatusMask.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "checked_type_support.hpp"

namespace ves::dds {

// Topic names (docs/cosimulation.md).
inline constexpr const char* kSensorsTopic = "ves/sensors";
inline constexpr const char* kActuatorsTopic = "ves/actuators";
inline constexpr const char* kLimitsTopic = "ves/limits";
inline constexpr const char* kSceneTopic = "ves/scene";
inline constexpr const char* kUserRequestsTopic = "ves/user_requests";
inline constexpr const char* kEventsTopic = "ves/events";
inline constexpr const char* kStatusTopic = "ves/status";

constexpr int kMaxDomainId = 232;  // Fast DDS/RTPS port mapping limit

// How a node joins DDS.
struct DdsConfig {
  int domain_id = 0;                  // 0..232 (option --domain_id)
  std::string profile = "ves_local";  // participant profile of the XML (--dds_profile)
  std::string qos_file;  // XML file (--qos_file); empty: the embedded idl/vesvision_qos.xml
  std::string partition = "vesvision";  // all endpoints of a run share one partition
  std::string node_name = "ves_node";   // participant name (shown by DDS tools)
  // Secure mode (--security): a role's folder made by scripts/ves-pki; empty: no DDS Security.
  std::string security_dir;
};

// The embedded copy of idl/vesvision_qos.xml (generated from the file at configure time).
const char* embedded_qos_xml();

// The GUID of a DDS writer (12 bytes participant prefix, 4 bytes entity id).
using WriterGuid = std::array<std::uint8_t, 16>;
// As 32 hex digits, prefix first (how DDS tools print it, without the separators).
std::string to_hex(const WriterGuid& guid);

using Clock = std::chrono::steady_clock;
using Millis = std::chrono::milliseconds;

// One DomainParticipant with one publisher and one subscriber in the configured partition.
class Participant {
 public:
  // Loads the XML profiles (once per process and file) and creates the participant.
  // Throws std::invalid_argument (bad domain id, unknown profile) or std::runtime_error.
  explicit Participant(const DdsConfig& config);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  const DdsConfig& config() const { return config_; }
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* subscriber() const { return subscriber_; }

  // Registers the type (once) and returns the topic (created once per name).
  eprosima::fastdds::dds::Topic* topic(const std::string& name,
                                       eprosima::fastdds::dds::TypeSupport type);

 private:
  DdsConfig config_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
};

// A typed writer created from the XML data_writer profile `profile`.
template <class T, class PubSubType>
class Writer {
 public:
  Writer(Participant& participant, const std::string& topic_name, const std::string& profile)
      : participant_(participant) {
    auto* topic = participant.topic(
        topic_name, eprosima::fastdds::dds::TypeSupport(new CheckedTypeSupport<PubSubType>()));
    writer_ = participant.publisher()->create_datawriter_with_profile(topic, profile);
    if (writer_ == nullptr)
      throw std::runtime_error("ves::dds::Writer: cannot create the writer of '" + topic_name +
                               "' with profile '" + profile + "'");
  }
  ~Writer() { participant_.publisher()->delete_datawriter(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Publishes one sample; false if DDS refused it (e.g. the history is full and blocked).
  bool write(T& sample) { return writer_->write(&sample); }
  // Number of matched readers.
  int matched() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  // Waits until every matched reliable reader acknowledged the samples written so far.
  bool wait_acknowledged(Millis timeout) {
    return writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
               static_cast<double>(timeout.count()) * 1e-3)) == ReturnCodeOk();
  }

 private:
  static eprosima::fastrtps::types::ReturnCode_t ReturnCodeOk() {
    return eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }
  Participant& participant_;
  eprosima::fastdds::dds::DataWriter* writer_ = nullptr;
};

// A typed reader created from the XML data_reader profile, with a WaitSet that wakes on data,
// on matching and on liveliness changes of the writers.
template <class T, class PubSubType>
class Reader {
 public:
  Reader(Participant& participant, const std::string& topic_name, const std::string& profile)
      : participant_(participant) {
    auto* topic = participant.topic(
        topic_name, eprosima::fastdds::dds::TypeSupport(new CheckedTypeSupport<PubSubType>()));
    reader_ = participant.subscriber()->create_datareader_with_profile(topic, profile);
    if (reader_ == nullptr)
      throw std::runtime_error("ves::dds::Reader: cannot create the reader of '" + topic_name +
                               "' with profile '" + profile + "'");
    auto& condition = reader_->get_statuscondition();
    condition.set_enabled_statuses(eprosima::fastdds::dds::StatusMask::data_available()
                                   << eprosima::fastdds::dds::StatusMask::liveliness_changed()
                                   << eprosima::fastdds::dds::StatusMask::subscription_matched());
    waitset_.attach_condition(condition);
  }
  ~Reader() {
    waitset_.detach_condition(reader_->get_statuscondition());
    participant_.subscriber()->delete_datareader(reader_);
  }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Takes the next valid sample; false if none is waiting. `writer` (if given) receives the
  // GUID of the writer that published it.
  bool take(T& out, WriterGuid* writer = nullptr) {
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&out, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        last_data_ = Clock::now();
        have_data_ = true;
        if (writer != nullptr)
          for (std::size_t i = 0; i < writer->size(); ++i)
            (*writer)[i] = info.publication_handle.value[i];
        return true;
      }
    }
    return false;
  }

  // Blocks until something happened on the reader (data, matching, liveliness) or the timeout
  // passed; returns false on timeout. The statuses are read (and so reset) here.
  bool wait_event(Millis timeout) {
    eprosima::fastdds::dds::ConditionSeq active;
    const auto rc = waitset_.wait(
        active, eprosima::fastrtps::Duration_t(static_cast<double>(timeout.count()) * 1e-3));
    refresh_status();
    return rc == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  }

  // Number of matched writers and of writers currently alive (liveliness).
  int matched() {
    refresh_status();
    return matched_;
  }
  int alive() {
    refresh_status();
    return alive_;
  }
  // A writer is alive: matched, and asserting liveliness or its data arrived within `recent`
  // (the first sample can overtake the first liveliness assertion).
  bool writer_alive(Millis recent) {
    refresh_status();
    if (matched_ == 0) return false;
    return alive_ > 0 || (have_data_ && Clock::now() - last_data_ < recent);
  }
  // Writers that lost liveliness or unmatched since construction (monotone counter).
  int lost_total() {
    refresh_status();
    return lost_total_;
  }

 private:
  void refresh_status() {
    eprosima::fastdds::dds::LivelinessChangedStatus live;
    reader_->get_liveliness_changed_status(live);
    alive_ = live.alive_count;
    lost_total_ += live.not_alive_count_change > 0 ? live.not_alive_count_change : 0;
    eprosima::fastdds::dds::SubscriptionMatchedStatus sub;
    reader_->get_subscription_matched_status(sub);
    matched_ = sub.current_count;
    if (sub.current_count_change < 0) lost_total_ += -sub.current_count_change;
  }
  Participant& participant_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::WaitSet waitset_;
  int matched_ = 0;
  int alive_ = 0;
  int lost_total_ = 0;
  bool have_data_ = false;
  Clock::time_point last_data_;
};

// A unique 64-bit id (time, pid and address entropy), used as run_id.
std::uint64_t make_run_id();

}  // namespace ves::dds
