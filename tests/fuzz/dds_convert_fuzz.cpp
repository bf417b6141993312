// libFuzzer harness: DDS samples from the network (idl/dds_convert.*). The bytes are a serialized
// payload (CDR encapsulation header, then the sample) as a DataReader receives it; byte 0
// chooses the topic: even Actuators (flight -> sim commands), odd UserRequests (viewer -> sim
// keys). It is deserialized by the type support the readers register (CheckedTypeSupport,
// TopicDataType::deserialize, Fast CDR) as a DataReader does, converted with from_idl, and used as
// the sim uses it: commands clamped to the hardware limits, keys applied to the user requests.
// Property: nothing but the documented refusals (from_idl's std::invalid_argument for an
// oversized flight state) leaves these calls; a payload that cannot be read gives false.
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <fastdds/rtps/common/SerializedPayload.h>

#include "checked_type_support.hpp"
#include "dds_convert.hpp"
#include "hardware_clamp.hpp"
#include "io/key_bindings.hpp"
#include "vesvisionPubSubTypes.h"

namespace {

// Deserializes the payload into `sample` with the type support the project's readers register
// (CheckedTypeSupport, idl/dds_node.hpp); false if refused.
template <typename PubSubType, typename Sample>
bool deserialize(const std::uint8_t* data, std::size_t size, Sample& sample) {
  ves::dds::CheckedTypeSupport<PubSubType> type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(size));
  if (size) std::memcpy(payload.data, data, size);
  payload.length = static_cast<std::uint32_t>(size);
  return type.deserialize(&payload, &sample);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0 || size > (1u << 20)) return 0;
  if (data[0] & 1) {
    ves::idl::UserRequest sample;
    if (!deserialize<ves::idl::UserRequestPubSubType>(data + 1, size - 1, sample)) return 0;
    const ves::UserRequestData request = ves::dds::from_idl(sample);
    ves::io::UserRequestState state;
    (void)ves::io::apply_key(request.key, state);
    return 0;
  }
  ves::idl::Actuators sample;
  if (!deserialize<ves::idl::ActuatorsPubSubType>(data + 1, size - 1, sample)) return 0;
  try {
    const ves::ActuatorsData actuators = ves::dds::from_idl(sample);
    const ves::HardwareLimitsData limits;
    if (actuators.gun_set)
      (void)ves::clamp_gun(limits, actuators.gun_current_A, actuators.gun_voltage_V);
  } catch (const std::invalid_argument&) {
    // An oversized flight state is refused (dds_convert.cpp, checked_flight_state).
  }
  return 0;
}
