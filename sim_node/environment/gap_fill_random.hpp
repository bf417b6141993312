// A small, portable, seedable random source for the solar wind gap filler.
//
// std::normal_distribution is implementation-defined, so filled values would differ between
// standard libraries; this generator is fully specified here: SplitMix64 (Steele, Lea & Flood,
// OOPSLA 2014) expands a 64-bit key into the state of xoshiro256++ (Blackman & Vigna, 2018),
// uniforms take its top 53 bits, normals come from the Box-Muller transform.
#pragma once

#include <cmath>
#include <cstdint>
#include <initializer_list>

namespace ves {

// One SplitMix64 step: advances `state` and returns a well-mixed 64-bit value.
inline std::uint64_t splitmix64_next(std::uint64_t& state) {
  state += 0x9E3779B97F4A7C15ull;
  std::uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Hash of a list of 64-bit words (order matters): the key of one gap or one extension block.
inline std::uint64_t gap_fill_key(std::initializer_list<std::uint64_t> words) {
  std::uint64_t state = 0x6A09E667F3BCC909ull;
  std::uint64_t key = 0;
  for (std::uint64_t word : words) {
    state ^= word;
    key = splitmix64_next(state);
  }
  return key;
}

class GapFillRandom {
 public:
  explicit GapFillRandom(std::uint64_t key) {
    std::uint64_t sm = key;
    for (auto& word : s_) word = splitmix64_next(sm);
  }

  // xoshiro256++ output.
  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[0] + s_[3], 23) + s_[0];
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in (0, 1): never exactly 0, so log() below is finite.
  double uniform_open() { return (static_cast<double>(next_u64() >> 11) + 0.5) * 0x1.0p-53; }

  // Standard normal deviate (Box-Muller, both deviates of a pair used).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double radius = std::sqrt(-2.0 * std::log(uniform_open()));
    const double angle = 6.283185307179586 * uniform_open();
    spare_ = radius * std::sin(angle);
    has_spare_ = true;
    return radius * std::cos(angle);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4] = {0, 0, 0, 0};
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace ves
