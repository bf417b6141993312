// The algorithm registry and the state hook: built-in algorithms come with their hooks, a
// shared library's hook is found with dlsym, and a library exporting only part of it is refused
// with a message naming the library and what is missing; so are a missing file, a library
// without flight_step() and one built against another vesflight.h API version.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "algorithm_registry.hpp"
#include "flight_runner.hpp"
#include "vesflight.h"

namespace {

TEST(AlgorithmRegistry, BuiltInsHaveTheStateHook) {
  for (const auto& name : ves::flight::builtin_algorithm_names()) {
    const auto a = ves::flight::find_algorithm(name);
    EXPECT_NE(a.state_size, nullptr) << name;
    EXPECT_NE(a.state_save, nullptr) << name;
    EXPECT_NE(a.state_restore, nullptr) << name;
  }
}

TEST(AlgorithmRegistry, ALibrarysStateHookIsLoaded) {
  ves::flight::FlightRunner runner(ves::flight::find_algorithm(VES_TEST_STATE_HOOK_COMPLETE));
  ASSERT_TRUE(runner.has_state_hook());
  ves::HardwareLimitsData limits;
  limits.nw = 0;
  runner.set_limits(limits);
  ves::SensorsData sensors;
  for (int k = 0; k < 3; ++k) runner.step(sensors);
  const auto after_three = runner.save_state();
  runner.step(sensors);
  EXPECT_NE(runner.save_state(), after_three);  // the library's counter moved on
  runner.restore_state(after_three);
  EXPECT_EQ(runner.save_state(), after_three);  // and came back through its restore
}

TEST(AlgorithmRegistry, ALibraryWithPartOfTheHookIsRefused) {
  const std::string path = VES_TEST_STATE_HOOK_PARTIAL;
  try {
    ves::flight::find_algorithm(path);
    FAIL() << "a library without flight_state_restore() was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("'" + path + "'"), std::string::npos) << why;
    EXPECT_NE(why.find("flight_state_restore() missing"), std::string::npos) << why;
    EXPECT_EQ(why.find("flight_state_save() missing"), std::string::npos) << why;
  }
}

// The message find_algorithm throws for `path` (empty if it loads).
std::string load_error(const std::string& path) {
  try {
    ves::flight::find_algorithm(path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(AlgorithmRegistry, AMissingLibraryIsNamed) {
  const std::string why = load_error("/nonexistent/libmine.so");
  EXPECT_NE(why.find("'/nonexistent/libmine.so' does not exist"), std::string::npos) << why;
}

TEST(AlgorithmRegistry, ALibraryWithoutStepIsRefused) {
  const std::string why = load_error(VES_TEST_WITHOUT_STEP);
  EXPECT_NE(why.find("does not export flight_step()"), std::string::npos) << why;
}

TEST(AlgorithmRegistry, ALibraryOfAnotherApiVersionIsRefused) {
  const std::string why = load_error(VES_TEST_WRONG_API_VERSION);
  const std::string expected =
      "built against vesflight.h API version " + std::to_string(VES_FLIGHT_API_VERSION + 1) +
      ", this program has version " + std::to_string(VES_FLIGHT_API_VERSION);
  EXPECT_NE(why.find(expected), std::string::npos) << why;
  EXPECT_EQ(load_error(VES_TEST_STATE_HOOK_COMPLETE), "");  // this version: accepted
}

}  // namespace
