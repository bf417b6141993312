// FNV-1a, 64-bit (Fowler, Noll, Vo; http://www.isthe.com/chongo/tech/comp/fnv/): the one hash
// of vesvision, over the bytes of values in memory (so doubles hash by their bit patterns).
// Used for the event script fingerprint and the bodies model signature stored in files, and for
// the state hashes of the determinism tests; a stored hash keeps its value only while this
// function and the order of the hashed bytes stay the same.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace ves {

class Fnv1a64 {
 public:
  static constexpr std::uint64_t kOffsetBasis = 0xcbf29ce484222325ull;  // 14695981039346656037
  static constexpr std::uint64_t kPrime = 0x100000001b3ull;             // 1099511628211

  constexpr Fnv1a64() = default;
  // Continues a hash from an earlier value (e.g. a hash of several arrays in turn).
  constexpr explicit Fnv1a64(std::uint64_t start) : hash_(start) {}

  void add_bytes(const void* data, std::size_t size_bytes) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size_bytes; ++i) {
      hash_ ^= bytes[i];
      hash_ *= kPrime;
    }
  }
  // The bytes of one trivially copyable value (its object representation).
  template <typename T>
  void add_value(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "Fnv1a64::add_value needs plain bytes");
    add_bytes(&value, sizeof value);
  }
  // The characters of a string (not its length).
  void add_text(std::string_view text) { add_bytes(text.data(), text.size()); }

  constexpr std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = kOffsetBasis;
};

// The FNV-1a 64 hash of a string's characters.
inline std::uint64_t fnv1a64(std::string_view text) {
  Fnv1a64 h;
  h.add_text(text);
  return h.value();
}

}  // namespace ves
