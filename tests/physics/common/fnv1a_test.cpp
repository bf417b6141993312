// FNV-1a 64 (physics/common/fnv1a.hpp) against the published test vectors of the FNV reference
// (http://www.isthe.com/chongo/tech/comp/fnv/, "FNV-1a 64-bit" column of its test suite), and
// the properties the callers rely on: hashing in pieces equals hashing the whole, and values
// hash by their bytes.
#include "physics/common/fnv1a.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <string>

namespace ves {
namespace {

TEST(Fnv1a64, PublishedTestVectors) {
  EXPECT_EQ(fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(fnv1a64("foobar"), 0x85944171f73967e8ull);
  EXPECT_EQ(Fnv1a64().value(), Fnv1a64::kOffsetBasis);
}

TEST(Fnv1a64, PiecesContinueTheHashOfTheWhole) {
  Fnv1a64 pieces;
  pieces.add_text("foo");
  Fnv1a64 continued(pieces.value());  // restart from a stored value
  continued.add_text("bar");
  EXPECT_EQ(continued.value(), fnv1a64("foobar"));
  pieces.add_bytes("bar", 3);
  EXPECT_EQ(pieces.value(), fnv1a64("foobar"));
}

TEST(Fnv1a64, ValuesHashByTheirBytes) {
  const double x = -0.0;
  char bytes[sizeof x];
  std::memcpy(bytes, &x, sizeof x);
  Fnv1a64 by_value, by_bytes;
  by_value.add_value(x);
  by_bytes.add_bytes(bytes, sizeof bytes);
  EXPECT_EQ(by_value.value(), by_bytes.value());
  Fnv1a64 plus_zero;
  plus_zero.add_value(0.0);
  EXPECT_NE(plus_zero.value(), by_value.value());  // -0.0 and +0.0 differ in their sign bit
}

}  // namespace
}  // namespace ves
