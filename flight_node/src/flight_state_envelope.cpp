// Flight state envelope encoding and checked decoding (flight_state_envelope.hpp).
#include "flight_state_envelope.hpp"

#include <stdexcept>

namespace ves::flight {

namespace {

constexpr char kMagic[4] = {'V', 'F', 'S', 'T'};
constexpr std::size_t kFixedBytes = 4 + 4 + 4 + 1 + 8;  // everything but the name and the state

void put_le(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

std::uint64_t get_le(const std::vector<std::uint8_t>& in, std::size_t at, int bytes) {
  std::uint64_t value = 0;
  for (int i = 0; i < bytes; ++i)
    value |= static_cast<std::uint64_t>(in[at + static_cast<std::size_t>(i)]) << (8 * i);
  return value;
}

[[noreturn]] void refuse(const std::vector<std::uint8_t>& bytes, const std::string& why) {
  throw std::invalid_argument("flight state of " + std::to_string(bytes.size()) + " bytes " + why);
}

}  // namespace

std::vector<std::uint8_t> encode_flight_state(const FlightStateContents& contents) {
  if (contents.algorithm.size() > kMaxFlightStateNameBytes)
    throw std::invalid_argument("ves::flight::encode_flight_state: algorithm name of " +
                                std::to_string(contents.algorithm.size()) +
                                " bytes is longer than " +
                                std::to_string(kMaxFlightStateNameBytes));
  std::vector<std::uint8_t> out;
  out.reserve(kFixedBytes + contents.algorithm.size() + contents.algorithm_state.size());
  for (const char c : kMagic) out.push_back(static_cast<std::uint8_t>(c));
  put_le(out, kFlightStateEnvelopeVersion, 4);
  put_le(out, contents.algorithm.size(), 4);
  out.insert(out.end(), contents.algorithm.begin(), contents.algorithm.end());
  out.push_back(contents.flight_init_done ? 1 : 0);
  put_le(out, contents.algorithm_state.size(), 8);
  out.insert(out.end(), contents.algorithm_state.begin(), contents.algorithm_state.end());
  return out;
}

FlightStateContents decode_flight_state(const std::vector<std::uint8_t>& bytes) {
  // Each length is checked against what is left before it is used.
  if (bytes.size() < kFixedBytes)
    refuse(bytes,
           "is truncated (an envelope has at least " + std::to_string(kFixedBytes) + " bytes)");
  for (std::size_t i = 0; i < 4; ++i)
    if (bytes[i] != static_cast<std::uint8_t>(kMagic[i]))
      refuse(bytes, "is not a vesvision flight state (no \"VFST\" magic)");
  const std::uint64_t version = get_le(bytes, 4, 4);
  if (version != kFlightStateEnvelopeVersion)
    refuse(bytes, "has envelope version " + std::to_string(version) + "; this program reads " +
                      std::to_string(kFlightStateEnvelopeVersion));
  const std::uint64_t name_bytes = get_le(bytes, 8, 4);
  if (name_bytes > kMaxFlightStateNameBytes || kFixedBytes + name_bytes > bytes.size())
    refuse(bytes,
           "is truncated or corrupt (algorithm name of " + std::to_string(name_bytes) + " bytes)");
  const std::size_t name_end = 12 + static_cast<std::size_t>(name_bytes);
  FlightStateContents out;
  out.algorithm.assign(bytes.begin() + 12, bytes.begin() + static_cast<std::ptrdiff_t>(name_end));
  const std::uint8_t init_flag = bytes[name_end];
  if (init_flag > 1)
    refuse(bytes, "is corrupt (flight_init flag " + std::to_string(init_flag) + ")");
  out.flight_init_done = init_flag == 1;
  const std::uint64_t state_bytes = get_le(bytes, name_end + 1, 8);
  const std::size_t state_at = name_end + 9;
  if (state_bytes != bytes.size() - state_at)
    refuse(bytes, "of algorithm '" + out.algorithm + "' is truncated or has trailing bytes: " +
                      "its algorithm state is " + std::to_string(state_bytes) + " bytes, " +
                      std::to_string(bytes.size() - state_at) + " follow");
  out.algorithm_state.assign(bytes.begin() + static_cast<std::ptrdiff_t>(state_at), bytes.end());
  return out;
}

}  // namespace ves::flight
