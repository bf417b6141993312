// CheckedTypeSupport (idl/checked_type_support.hpp): a forged sample that makes Fast CDR throw
// is refused (deserialize returns false) instead of unwinding through Fast DDS and ending the
// process. Regression of the first finding of tests/fuzz/dds_convert_fuzz (its input is
// tests/fuzz/corpus/dds_convert_fuzz/regression_actuators_bool_byte).
#include "checked_type_support.hpp"

#include <gtest/gtest.h>

#include <fastcdr/exceptions/BadParamException.h>
#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstdint>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "vesvisionPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;
using ves::dds::CheckedTypeSupport;

SerializedPayload_t payload_of(const std::vector<std::uint8_t>& bytes) {
  SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::copy(bytes.begin(), bytes.end(), payload.data);
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return payload;
}

// A valid Actuators sample, serialized as a DataWriter does.
std::vector<std::uint8_t> actuators_bytes() {
  ves::idl::Actuators sample;
  sample.run_id(7);
  sample.tick(42);
  sample.time_s(21.0);
  sample.gun_set(true);
  sample.gun_current_A(0.01);
  ves::idl::ActuatorsPubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

// Byte offset of Actuators.gun_set: 4 bytes of encapsulation, run_id, tick, time_s (8 each).
constexpr std::size_t kGunSetOffset = 4 + 8 + 8 + 8;

TEST(CheckedTypeSupport, AcceptsAValidSample) {
  const std::vector<std::uint8_t> bytes = actuators_bytes();
  ASSERT_EQ(bytes.at(kGunSetOffset), 1);  // the layout assumed by the tests below
  SerializedPayload_t payload = payload_of(bytes);
  ves::idl::Actuators out;
  CheckedTypeSupport<ves::idl::ActuatorsPubSubType> type;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out.tick(), 42u);
  EXPECT_TRUE(out.gun_set());
  EXPECT_EQ(out.gun_current_A(), 0.01);
}

TEST(CheckedTypeSupport, RefusesABooleanByteOtherThanZeroOrOne) {
  std::vector<std::uint8_t> bytes = actuators_bytes();
  bytes.at(kGunSetOffset) = 2;  // a forged boolean
  // The generated type support lets Fast CDR's exception out (what crashed the sim)...
  {
    SerializedPayload_t payload = payload_of(bytes);
    ves::idl::Actuators out;
    ves::idl::ActuatorsPubSubType raw;
    EXPECT_THROW(raw.deserialize(&payload, &out), eprosima::fastcdr::exception::BadParamException);
  }
  // ...the one the readers register refuses the sample.
  SerializedPayload_t payload = payload_of(bytes);
  ves::idl::Actuators out;
  CheckedTypeSupport<ves::idl::ActuatorsPubSubType> type;
  EXPECT_FALSE(type.deserialize(&payload, &out));
}

TEST(CheckedTypeSupport, RefusesTheFuzzerFinding) {
  std::ifstream in(std::string(VES_SOURCE_DIR) +
                       "/tests/fuzz/corpus/dds_convert_fuzz/regression_actuators_bool_byte",
                   std::ios::binary);
  ASSERT_TRUE(in) << "the regression input is missing";
  std::vector<std::uint8_t> bytes{std::istreambuf_iterator<char>(in), {}};
  ASSERT_GT(bytes.size(), 1u);
  bytes.erase(bytes.begin());  // byte 0 chose the topic (Actuators) in the harness
  SerializedPayload_t payload = payload_of(bytes);
  ves::idl::Actuators out;
  CheckedTypeSupport<ves::idl::ActuatorsPubSubType> type;
  EXPECT_FALSE(type.deserialize(&payload, &out));
}

}  // namespace
