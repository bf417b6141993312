// Option sc_inertia: the text forms of an inertia tensor (io/inertia_text.hpp) and the option's
// messages for bad values.
#include "io/inertia_text.hpp"

#include <gtest/gtest.h>

#include <string>

#include "io/options.hpp"

namespace ves::io {
namespace {

TEST(InertiaText, EmptyMeansNoTensor) {
  Mat3 I = Mat3::Identity();
  EXPECT_EQ(parse_inertia_tensor_text("", I), "");
  EXPECT_TRUE(I.isZero());
  I = Mat3::Identity();
  EXPECT_EQ(parse_inertia_tensor_text("   ", I), "");
  EXPECT_TRUE(I.isZero());
}

TEST(InertiaText, ThreePrincipalMoments) {
  Mat3 I;
  ASSERT_EQ(parse_inertia_tensor_text("300, 400,500", I), "");
  EXPECT_EQ(I, Mat3(Vec3(300.0, 400.0, 500.0).asDiagonal()));
}

TEST(InertiaText, SixComponentsInTheOrderXxYyZzXyXzYz) {
  Mat3 I;
  ASSERT_EQ(parse_inertia_tensor_text("400,500,600,-10,20,+30.5", I), "");
  Mat3 expected;
  expected << 400.0, -10.0, 20.0,  //
      -10.0, 500.0, 30.5,          //
      20.0, 30.5, 600.0;
  EXPECT_EQ(I, expected);
}

TEST(InertiaText, BadTextsSayWhatIsWrong) {
  const Mat3 untouched = Mat3::Identity();
  auto reason = [&](const std::string& text) {
    Mat3 I = untouched;
    const std::string why = parse_inertia_tensor_text(text, I);
    EXPECT_EQ(I, untouched) << text;  // nothing is set on an error
    return why;
  };
  EXPECT_NE(reason("300,400").find("got 2 numbers"), std::string::npos);
  EXPECT_NE(reason("1,2,3,4").find("expected 3 principal moments"), std::string::npos);
  EXPECT_NE(reason("300,abc,500").find("component 2 (\"abc\") is not a number"), std::string::npos)
      << reason("300,abc,500");
  EXPECT_NE(reason("300,,500").find("component 2"), std::string::npos);
  EXPECT_NE(reason("300,400,inf").find("not a finite number"), std::string::npos)
      << reason("300,400,inf");
  EXPECT_NE(reason("300,400,1e999").find("not a finite number"), std::string::npos);
  EXPECT_NE(reason("100,100,300").find("triangle inequalities"), std::string::npos);
  EXPECT_NE(reason("0,100,100").find("positive definite"), std::string::npos);
  EXPECT_NE(reason("100,100,100,200,0,0").find("positive definite"), std::string::npos);
}

TEST(InertiaText, TheOptionNamesItselfAndTheValue) {
  Options o;
  EXPECT_EQ(o.get<std::string>("sc_inertia"), "");
  o.set("sc_inertia", "300,400,500,1,2,3", "command line");
  EXPECT_EQ(o.values().sc_inertia_text, "300,400,500,1,2,3");
  try {
    o.set("sc_inertia", "100,100,300", "run.conf:7");
    FAIL() << "no error";
  } catch (const OptionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("run.conf:7"), std::string::npos) << what;
    EXPECT_NE(what.find("option sc_inertia"), std::string::npos) << what;
    EXPECT_NE(what.find("100,100,300"), std::string::npos) << what;
    EXPECT_NE(what.find("triangle inequalities"), std::string::npos) << what;
  }
  EXPECT_EQ(o.values().sc_inertia_text, "300,400,500,1,2,3");  // the bad value was not taken
}

}  // namespace
}  // namespace ves::io
