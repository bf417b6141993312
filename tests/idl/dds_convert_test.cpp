// The DDS conversions of the flight state protocol fields (dds_convert.hpp, vesvision.idl):
// Sensors.flight_state_requested, Actuators.has_state_hook / flight_state, HardwareLimits.run_id /
// restore_flight_state survive plain struct -> IDL type -> CDR bytes -> IDL type -> plain struct
// unchanged; a blob over 16 MiB is refused with an error naming the field, in both directions;
// a hostile CDR sample claiming a huge blob is refused by the deserializer. A Scene, with what
// the sim's options ask of viewers (record_frames, fog), survives the same round trip.
#include <gtest/gtest.h>

#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds_convert.hpp"
#include "vesvisionPubSubTypes.h"

namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

// CDR bytes of an IDL sample (what DDS sends).
template <class PubSubType, class T>
SerializedPayload_t serialize(T sample) {
  PubSubType type;
  SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return payload;
}

template <class PubSubType, class T>
bool deserialize(SerializedPayload_t& payload, T& out) {
  PubSubType type;
  return type.deserialize(&payload, &out);
}

template <class PubSubType, class T>
T wire_round_trip(const T& sample) {
  auto payload = serialize<PubSubType>(sample);
  T out;
  EXPECT_TRUE(deserialize<PubSubType>(payload, out));
  return out;
}

// A blob with every byte value, so no byte is lost or changed on the way.
std::vector<std::uint8_t> every_byte(std::size_t n) {
  std::vector<std::uint8_t> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>((i * 131 + 7) & 0xff);
  return b;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(DdsConvert, SensorsCarryTheStateRequest) {
  for (const bool requested : {false, true}) {
    ves::SensorsData in;
    in.tick = 41;
    in.tethers.resize(2);
    in.tether0_cut = true;
    in.flight_state_requested = requested;
    const auto out =
        ves::dds::from_idl(wire_round_trip<ves::idl::SensorsPubSubType>(ves::dds::to_idl(in)));
    EXPECT_EQ(out.flight_state_requested, requested);
    EXPECT_EQ(out.tick, 41u);
    EXPECT_TRUE(out.tether0_cut);
  }
}

TEST(DdsConvert, ActuatorsCarryTheHookFlagAndTheState) {
  for (const std::size_t n :
       {std::size_t{0}, std::size_t{1}, std::size_t{941}, std::size_t{70000}}) {
    ves::ActuatorsData in;
    in.run_id = 0x0123456789abcdefULL;
    in.tick = 77;
    in.gun_set = true;
    in.gun_voltage_V = 2e4;
    ves::CommandRecord c;
    c.kind = ves::CommandKind::kWriteMessage;
    c.text = "hello";
    in.commands.push_back(c);
    in.has_state_hook = n != 1;  // both values
    in.flight_state = every_byte(n);
    const auto out =
        ves::dds::from_idl(wire_round_trip<ves::idl::ActuatorsPubSubType>(ves::dds::to_idl(in)));
    EXPECT_EQ(out.has_state_hook, in.has_state_hook) << n;
    EXPECT_EQ(out.flight_state, in.flight_state) << n;
    EXPECT_TRUE(out == in) << n;  // the commands
    EXPECT_EQ(out.run_id, in.run_id);
  }
}

TEST(DdsConvert, HardwareLimitsCarryTheRunIdAndTheStateToRestore) {
  ves::HardwareLimitsData in;
  in.nw = 12;
  in.run_id = 0xfedcba9876543210ULL;
  in.restore_flight_state = every_byte(3001);
  const auto out =
      ves::dds::from_idl(wire_round_trip<ves::idl::HardwareLimitsPubSubType>(ves::dds::to_idl(in)));
  EXPECT_TRUE(out == in);  // every field, the two new ones included
  EXPECT_EQ(out.run_id, 0xfedcba9876543210ULL);
  EXPECT_EQ(out.restore_flight_state, in.restore_flight_state);
  in.restore_flight_state.clear();  // a fresh run
  EXPECT_TRUE(ves::dds::from_idl(
                  wire_round_trip<ves::idl::HardwareLimitsPubSubType>(ves::dds::to_idl(in))) == in);
}

TEST(DdsConvert, AStateOver16MiBIsRefusedNamingTheField) {
  const std::size_t limit = ves::kMaxFlightStateBytes;
  ASSERT_EQ(limit, std::size_t{16} << 20);
  ves::idl::Actuators actuators;
  actuators.flight_state(std::vector<std::uint8_t>(limit, 0x5a));  // at the limit: accepted
  EXPECT_EQ(ves::dds::from_idl(actuators).flight_state.size(), limit);
  actuators.flight_state().push_back(0);  // one byte over (a hostile flight node)
  const std::string why = error_of([&] { ves::dds::from_idl(actuators); });
  EXPECT_NE(why.find("Actuators.flight_state"), std::string::npos) << why;
  EXPECT_NE(why.find("16 MiB"), std::string::npos) << why;

  ves::idl::HardwareLimits limits;
  limits.restore_flight_state(std::vector<std::uint8_t>(limit + 1, 0xa5));
  const std::string why_limits = error_of([&] { ves::dds::from_idl(limits); });
  EXPECT_NE(why_limits.find("HardwareLimits.restore_flight_state"), std::string::npos)
      << why_limits;

  // Nor is one sent.
  ves::ActuatorsData plain;
  plain.flight_state.assign(limit + 1, 1);
  EXPECT_NE(error_of([&] { ves::dds::to_idl(plain); }), "");
  ves::HardwareLimitsData plain_limits;
  plain_limits.restore_flight_state.assign(limit + 1, 1);
  EXPECT_NE(error_of([&] { ves::dds::to_idl(plain_limits); }), "");
}

// A Scene with every field set to a value of its own.
ves::SceneData full_scene(bool record_frames, bool fog) {
  ves::SceneData s;
  s.tick = 123456789012ULL;
  s.time_s = 10800.5;
  s.spin_period_s = 2499.25;
  s.tethers = {{{0, 0, 0}, {1, 2, 3}}, {{0, 0, 0}, {-4, 5, -6}, {7, -8, 9}}};
  s.remote_units_m = {{1, 2, 3}, {-4, 5, -6}};
  s.auxtethers = {{{1, 2, 3}, {-4, 5, -6}}};
  s.extratethers = {{{1, 1, 1}, {2, 2, 2}, {3, 3, 3}}};
  s.spacecraft_m = {0.5, -0.25, 0.125};
  s.wind_direction = {0.6, 0.8, 0};
  s.delta_v_m_s = {1e-3, -2e-3, 3e-3};
  s.gun_voltage_V = 2e4;
  s.potdrops_V = {1.5, -2.5};
  s.info = "info";
  s.message = "message\nline 2";
  s.window_title = "title";
  s.rcamera_m = 7000;
  s.solar_wind_epoch_s = 1577836800;
  s.record_frames = record_frames;
  s.fog = fog;
  s.solar_wind_history = {{10, 5e6, 4e5, false}, {70, 6e6, 4.5e5, true}};
  s.thrust_history = {{10, 1e-3, 2e4}, {20, 2e-3, 1e4}};
  ves::SceneBodyData b;
  b.type = "box";
  b.position_m = {1, 2, 3};
  b.size_m = {0.1, 0.2, 0.3};
  b.colour_rgb = {0.2, 0.9, 0.3};
  b.attitude_q = {0.5, 0.5, 0.5, 0.5};
  s.bodies = {b};
  return s;
}

TEST(DdsConvert, SceneCarriesEveryFieldAndWhatTheSimAsksOfViewers) {
  for (const bool record_frames : {false, true}) {
    for (const bool fog : {false, true}) {
      const ves::SceneData in = full_scene(record_frames, fog);
      const ves::SceneData out =
          ves::dds::from_idl(wire_round_trip<ves::idl::ScenePubSubType>(ves::dds::to_idl(in)));
      EXPECT_EQ(out.record_frames, record_frames);
      EXPECT_EQ(out.fog, fog);
      EXPECT_EQ(out.tick, in.tick);
      EXPECT_EQ(out.time_s, in.time_s);
      EXPECT_EQ(out.spin_period_s, in.spin_period_s);
      EXPECT_EQ(out.tethers, in.tethers);
      EXPECT_EQ(out.remote_units_m, in.remote_units_m);
      EXPECT_EQ(out.auxtethers, in.auxtethers);
      EXPECT_EQ(out.extratethers, in.extratethers);
      EXPECT_EQ(out.spacecraft_m, in.spacecraft_m);
      EXPECT_EQ(out.wind_direction, in.wind_direction);
      EXPECT_EQ(out.delta_v_m_s, in.delta_v_m_s);
      EXPECT_EQ(out.gun_voltage_V, in.gun_voltage_V);
      EXPECT_EQ(out.potdrops_V, in.potdrops_V);
      EXPECT_EQ(out.info, in.info);
      EXPECT_EQ(out.message, in.message);
      EXPECT_EQ(out.window_title, in.window_title);
      EXPECT_EQ(out.rcamera_m, in.rcamera_m);
      EXPECT_EQ(out.solar_wind_epoch_s, in.solar_wind_epoch_s);
      ASSERT_EQ(out.solar_wind_history.size(), 2u);
      EXPECT_EQ(out.solar_wind_history[1].time_s, 70);
      EXPECT_EQ(out.solar_wind_history[1].density_m3, 6e6);
      EXPECT_EQ(out.solar_wind_history[1].speed_m_s, 4.5e5);
      EXPECT_TRUE(out.solar_wind_history[1].filled);
      EXPECT_FALSE(out.solar_wind_history[0].filled);
      ASSERT_EQ(out.thrust_history.size(), 2u);
      EXPECT_EQ(out.thrust_history[1].time_s, 20);
      EXPECT_EQ(out.thrust_history[1].thrust_N, 2e-3);
      EXPECT_EQ(out.thrust_history[1].gun_voltage_V, 1e4);
      ASSERT_EQ(out.bodies.size(), 1u);
      EXPECT_EQ(out.bodies[0].type, "box");
      EXPECT_EQ(out.bodies[0].position_m, in.bodies[0].position_m);
      EXPECT_EQ(out.bodies[0].size_m, in.bodies[0].size_m);
      EXPECT_EQ(out.bodies[0].colour_rgb, in.bodies[0].colour_rgb);
      EXPECT_EQ(out.bodies[0].attitude_q, in.bodies[0].attitude_q);
    }
  }
}

// The CDR length of a sequence<octet> that ends the sample, located by its contents.
std::size_t length_field_before(const SerializedPayload_t& payload,
                                const std::vector<std::uint8_t>& contents) {
  const auto* begin = payload.data;
  const auto* end = payload.data + payload.length;
  const auto* at = std::search(begin, end, contents.begin(), contents.end());
  EXPECT_NE(at, end);
  return static_cast<std::size_t>(at - begin) - 4;
}

TEST(DdsConvert, ACdrSampleClaimingAHugeStateIsRefused) {
  const std::vector<std::uint8_t> marker = {0xde, 0xad, 0xbe, 0xef, 0x01, 0x02, 0x03, 0x04};
  ves::ActuatorsData in;
  in.flight_state = marker;
  auto payload = serialize<ves::idl::ActuatorsPubSubType>(ves::dds::to_idl(in));
  const std::size_t at = length_field_before(payload, marker);
  const std::uint32_t claimed = 0xfffffff0u;  // ~4 GiB, with 8 bytes behind it
  std::memcpy(payload.data + at, &claimed, sizeof claimed);
  ves::idl::Actuators out;
  EXPECT_FALSE(deserialize<ves::idl::ActuatorsPubSubType>(payload, out));

  ves::HardwareLimitsData limits;
  limits.restore_flight_state = marker;
  auto limits_payload = serialize<ves::idl::HardwareLimitsPubSubType>(ves::dds::to_idl(limits));
  std::memcpy(limits_payload.data + length_field_before(limits_payload, marker), &claimed,
              sizeof claimed);
  ves::idl::HardwareLimits limits_out;
  EXPECT_FALSE(deserialize<ves::idl::HardwareLimitsPubSubType>(limits_payload, limits_out));
}

}  // namespace
