// The option registry (io/options.cpp) is the one source of every option's default. The
// string engine keeps in-class defaults in StringRigParams too, because the physics core and
// its tests are built and run without io/ (seed Table 1 rigs in tests/validation); this test
// fails on any option whose two defaults differ, bit for bit, and on a registry whose
// string-engine options are not the fields the engine reads.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>
#include <type_traits>
#include <variant>

#include "io/options.hpp"
#include "physics/string/string_params.hpp"

namespace ves::io {
namespace {

// Bitwise equality (so that 0.0 and -0.0 differ), plain equality for the other types.
template <typename T>
bool same_value(const T& a, const T& b) {
  if constexpr (std::is_same_v<T, double>) {
    return std::memcmp(&a, &b, sizeof a) == 0;
  } else {
    return a == b;
  }
}

TEST(OptionDefaults, StringEngineInClassDefaultsEqualTheRegistry) {
  const SimOptions from_registry = Options().values();
  SimOptions from_engine;  // its StringRigParams base holds the engine's in-class defaults
  static_cast<StringRigParams&>(from_engine) = StringRigParams{};
  int compared = 0;
  for (const OptionSpec& spec : option_registry()) {
    if (!spec.string_engine_parameter) continue;
    std::visit(
        [&](auto member) {
          EXPECT_TRUE(same_value(from_registry.*member, from_engine.*member))
              << "option " << spec.name << ": the registry's default is " << spec.default_text
              << " but StringRigParams' in-class default differs (string_params.hpp)";
        },
        spec.field);
    ++compared;
  }
  EXPECT_GE(compared, 60);  // Table 1's engine options and the added ones
}

// A changed default in the registry must show up here: the comparison above is not vacuous.
TEST(OptionDefaults, ADifferentValueIsCaught) {
  const OptionSpec* spec = find_option("rw");
  ASSERT_NE(spec, nullptr);
  ASSERT_TRUE(spec->string_engine_parameter);
  Options changed;
  changed.set("rw", "1.9e-5", "test");
  const SimOptions values = changed.values();
  const StringRigParams engine;
  EXPECT_FALSE(same_value(values.rw, engine.rw));
  EXPECT_FALSE(same_value(0.0, -0.0));
}

// The options that are not string-engine parameters are not fields of StringRigParams (so a
// run's options are never silently ignored by the engine, nor duplicated in it).
TEST(OptionDefaults, RunOptionsAreNotEngineFields) {
  std::set<std::string> engine_options;
  for (const OptionSpec& spec : option_registry()) {
    if (spec.string_engine_parameter) engine_options.insert(spec.name);
  }
  for (const char* name : {"Nw", "Np", "CFL", "gun_maxpower", "reel_maxacc", "thermal_dt"}) {
    EXPECT_EQ(engine_options.count(name), 1u) << name;
  }
  for (const char* name : {"tmax", "dt_flightalgo", "realsw", "pacing", "domain_id", "seed"}) {
    EXPECT_EQ(engine_options.count(name), 0u) << name;
  }
}

}  // namespace
}  // namespace ves::io
