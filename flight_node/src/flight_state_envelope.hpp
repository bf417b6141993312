// The flight state envelope: the bytes FlightRunner::save_state() returns and restore_state()
// takes. It wraps the algorithm's own state (vesflight.h flight_state_save, opaque here) with
// what the runner needs to continue the run, and names the algorithm so that the state of one
// algorithm is never restored into another.
//
// Layout (integers little-endian, whatever the machine):
//   offset 0       4 bytes  magic "VFST"
//          4       u32      envelope version (kFlightStateEnvelopeVersion)
//          8       u32      n, length of the algorithm name (at most kMaxFlightStateNameBytes)
//          12      n bytes  algorithm name (FlightRunner: a built-in's name, a library's file name)
//          12+n    u8       1 if flight_init() already ran in the saved run, else 0
//          13+n    u64      m, length of the algorithm's state
//          21+n    m bytes  the algorithm's state
// and nothing after it.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace ves::flight {

constexpr std::uint32_t kFlightStateEnvelopeVersion = 1;
constexpr std::size_t kMaxFlightStateNameBytes = 4096;

// What an envelope holds.
struct FlightStateContents {
  std::string algorithm;                      // the algorithm that saved it
  bool flight_init_done = false;              // flight_init() had run in the saved run
  std::vector<std::uint8_t> algorithm_state;  // its flight_state_save() bytes
};

// Packs `contents` into an envelope. Throws std::invalid_argument if the name is longer than
// kMaxFlightStateNameBytes.
std::vector<std::uint8_t> encode_flight_state(const FlightStateContents& contents);

// Unpacks an envelope. Throws std::invalid_argument saying what is wrong (truncated, not a
// flight state, another envelope version, trailing bytes); never reads past `bytes`.
FlightStateContents decode_flight_state(const std::vector<std::uint8_t>& bytes);

}  // namespace ves::flight
