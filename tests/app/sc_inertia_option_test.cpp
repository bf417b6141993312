// Option sc_inertia through sim_node: the option text reaches the rig's spacecraft body
// (string_rig_params), and a text that bypassed the option rule is still refused by name.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "app_test_util.hpp"

namespace ves::app {
namespace {

TEST(ScInertiaOption, DefaultIsTheSphereAndATensorReachesTheRig) {
  EXPECT_TRUE(string_rig_params(test::make_options({})).sc_inertia.isZero());
  const StringRigParams p =
      string_rig_params(test::make_options({"sc_inertia=400,500,600,-10,20,30"}));
  Mat3 expected;
  expected << 400.0, -10.0, 20.0,  //
      -10.0, 500.0, 30.0,          //
      20.0, 30.0, 600.0;
  EXPECT_EQ(p.sc_inertia, expected);
  EXPECT_EQ(string_rig_params(test::make_options({"sc_inertia=300,400,500"})).sc_inertia,
            Mat3(Vec3(300.0, 400.0, 500.0).asDiagonal()));
}

TEST(ScInertiaOption, BadTextOutsideTheOptionRuleIsRefusedByName) {
  io::SimOptions o = test::make_options({});
  o.sc_inertia_text = "300,-400,500";  // set directly, not through io::Options
  try {
    string_rig_params(o);
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("option sc_inertia = '300,-400,500' is invalid"), std::string::npos)
        << what;
  }
}

}  // namespace
}  // namespace ves::app
