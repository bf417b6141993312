// Participant creation from the vesvision XML profile (see dds_node.hpp).
#include "dds_node.hpp"

#include <unistd.h>

#include <cstring>
#include <mutex>
#include <random>
#include <set>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>

#include "dds_security.hpp"

namespace ves::dds {

namespace fdds = eprosima::fastdds::dds;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {

// XML profiles are process-global in Fast DDS: load each source once.
void load_profiles_once(const std::string& qos_file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard<std::mutex> lock(mutex);
  const std::string key = qos_file.empty() ? std::string("<embedded>") : qos_file;
  if (loaded.count(key) != 0) return;
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  ReturnCode_t rc;
  if (qos_file.empty()) {
    const char* xml = embedded_qos_xml();
    rc = factory->load_XML_profiles_string(xml, std::strlen(xml));
  } else {
    rc = factory->load_XML_profiles_file(qos_file);
  }
  if (rc != ReturnCode_t::RETCODE_OK)
    throw std::invalid_argument("ves::dds::Participant: cannot load the QoS profiles from '" + key +
                                "' (missing file or invalid XML)");
  loaded.insert(key);
}

}  // namespace

Participant::Participant(const DdsConfig& config) : config_(config) {
  if (config.domain_id < 0 || config.domain_id > kMaxDomainId)
    throw std::invalid_argument("ves::dds::Participant: domain id " +
                                std::to_string(config.domain_id) + " is outside 0.." +
                                std::to_string(kMaxDomainId));
  if (config.partition.empty())
    throw std::invalid_argument("ves::dds::Participant: the partition name must not be empty");
  load_profiles_once(config.qos_file);
  auto* factory = fdds::DomainParticipantFactory::get_instance();
  fdds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(config.profile, qos) != ReturnCode_t::RETCODE_OK)
    throw std::invalid_argument("ves::dds::Participant: unknown participant profile '" +
                                config.profile + "' (profiles: ves_local, ves_shm, ves_udp)");
  qos.name(config.node_name);
  // Secure mode: explain a bad setup in words first (Fast DDS 2.9.1 mostly fails silently).
  if (!config.security_dir.empty()) {
    check_security(config.security_dir, config.partition, config.domain_id);
    add_security_properties(config.security_dir, qos);
  }
  const auto domain = static_cast<fdds::DomainId_t>(config.domain_id);
  // A participant id of its own rather than the lowest free one: a node restarted after a
  // SIGKILL would otherwise take the dead process's id and with it its shared-memory ports,
  // which the surviving peers still have mapped to the dead listener (Fast DDS 2.9; measured:
  // a flight node restarted next to a running sim got no Sensors in ~1 of 6 restarts, 0 of 40
  // with this). Ids 0..31 are the ones the initial peers (maxInitialPeersRange) reach; if the
  // id is taken, the lowest free one as before.
  if (qos.wire_protocol().participant_id < 0) {
    fdds::DomainParticipantQos own = qos;
    std::random_device device;
    own.wire_protocol().participant_id = static_cast<int32_t>(device() % 32u);
    participant_ = factory->create_participant(domain, own);
  }
  if (participant_ == nullptr) participant_ = factory->create_participant(domain, qos);
  if (participant_ == nullptr)
    throw std::runtime_error(
        "ves::dds::Participant: cannot create a participant on domain " +
        std::to_string(config.domain_id) + " with profile '" + config.profile + "'" +
        (config.security_dir.empty() ? std::string()
                                     : " and --security " + config.security_dir +
                                           " (the preflight check passed: see Fast DDS's log)"));
  // Every endpoint of a run lives in one partition, so parallel runs never cross.
  fdds::PublisherQos pub_qos = participant_->get_default_publisher_qos();
  pub_qos.partition().push_back(config.partition.c_str());
  publisher_ = participant_->create_publisher(pub_qos);
  fdds::SubscriberQos sub_qos = participant_->get_default_subscriber_qos();
  sub_qos.partition().push_back(config.partition.c_str());
  subscriber_ = participant_->create_subscriber(sub_qos);
  if (publisher_ == nullptr || subscriber_ == nullptr) {
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);
    throw std::runtime_error("ves::dds::Participant: cannot create the publisher/subscriber");
  }
}

Participant::~Participant() {
  participant_->delete_contained_entities();
  fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

fdds::Topic* Participant::topic(const std::string& name, fdds::TypeSupport type) {
  auto found = topics_.find(name);
  if (found != topics_.end()) return found->second;
  const std::string type_name = type.get_type_name();
  if (participant_->find_type(type_name).empty()) type.register_type(participant_);
  auto* t = participant_->create_topic(name, type_name, fdds::TOPIC_QOS_DEFAULT);
  if (t == nullptr)
    throw std::runtime_error("ves::dds::Participant: cannot create topic '" + name + "'");
  topics_[name] = t;
  return t;
}

std::string to_hex(const WriterGuid& guid) {
  static const char digits[] = "0123456789abcdef";
  std::string out;
  for (const std::uint8_t byte : guid) {
    out += digits[byte >> 4];
    out += digits[byte & 15];
  }
  return out;
}

std::uint64_t make_run_id() {
  std::random_device device;
  const std::uint64_t a = (static_cast<std::uint64_t>(device()) << 32) ^ device();
  const auto now = static_cast<std::uint64_t>(Clock::now().time_since_epoch().count());
  const std::uint64_t id = a ^ now ^ (static_cast<std::uint64_t>(::getpid()) << 17);
  return id == 0 ? 1 : id;  // 0 means "no run" (in-process)
}

}  // namespace ves::dds
