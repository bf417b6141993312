// The generated type support of a topic, hardened against hostile samples.
//
// fastddsgen's PubSubType::deserialize catches only Fast CDR's NotEnoughMemoryException; Fast
// CDR 1.0 throws BadParamException for a boolean byte other than 0 or 1 (and other
// fastcdr::exception::Exception for malformed data), which would unwind through Fast DDS's
// take_next_sample() and end the process on one forged sample from any participant on the
// domain (found by tests/fuzz/dds_convert_fuzz). Here every Fast CDR exception refuses the
// sample instead: deserialize returns false, and Fast DDS drops it.
#pragma once

#include <fastcdr/exceptions/Exception.h>
#include <fastdds/rtps/common/SerializedPayload.h>

namespace ves::dds {

template <class PubSubType>
class CheckedTypeSupport : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;  // malformed payload: refused
    }
  }
};

}  // namespace ves::dds
