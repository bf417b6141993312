// Algorithm parameters (flight_node/src/algorithm_parameters.hpp): parsing NAME=VALUE lists and
// ves_get_parameter() through the FlightRunner's API context.
#include <gtest/gtest.h>

#include <string>

#include "algorithm_parameters.hpp"
#include "flight_runner.hpp"
#include "vesflight.h"

namespace {

using ves::flight::parse_algorithm_parameters;

std::string error_of(const std::vector<std::string>& items) {
  try {
    parse_algorithm_parameters(items);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(AlgorithmParameters, ParsesListsAndRepeats) {
  const auto p = parse_algorithm_parameters({"sail_angle_deg=30,gain=-1.5e-3", "n2=4"});
  ASSERT_EQ(p.size(), 3u);
  EXPECT_EQ(p.at("sail_angle_deg"), 30.0);
  EXPECT_EQ(p.at("gain"), -1.5e-3);
  EXPECT_EQ(p.at("n2"), 4.0);
  EXPECT_TRUE(parse_algorithm_parameters({""}).empty());
}

TEST(AlgorithmParameters, RejectsBadItemsNamingThem) {
  EXPECT_NE(error_of({"sail_angle_deg"}).find("'sail_angle_deg': expected NAME=VALUE"),
            std::string::npos);
  EXPECT_NE(error_of({"2x=1"}).find("'2x=1': NAME must be"), std::string::npos);
  EXPECT_NE(error_of({"a-b=1"}).find("NAME must be"), std::string::npos);
  EXPECT_NE(error_of({"x=abc"}).find("'x=abc': VALUE must be a finite number"), std::string::npos);
  EXPECT_NE(error_of({"x=nan"}).find("finite"), std::string::npos);
  EXPECT_NE(error_of({"x=1e999"}).find("finite"), std::string::npos);
  EXPECT_NE(error_of({"x="}).find("finite"), std::string::npos);
  EXPECT_NE(error_of({"x=1", "x=2"}).find("'x' is given twice"), std::string::npos);
}

TEST(AlgorithmParameters, ReadThroughTheApiContext) {
  const ves::flight::AlgorithmParameters p = {{"k", 2.5}};
  ves::flight::ApiContext context;
  context.parameters = &p;
  double v = -1.0;
  EXPECT_EQ(ves_get_parameter("k", &v), VES_EUNAVAIL);  // outside a step: no context
  ves::flight::ApiContext* previous = ves::flight::ves_set_api_context(&context);
  EXPECT_EQ(ves_get_parameter("k", &v), VES_OK);
  EXPECT_EQ(v, 2.5);
  v = -1.0;
  EXPECT_EQ(ves_get_parameter("other", &v), VES_EUNAVAIL);
  EXPECT_EQ(v, -1.0);  // unchanged
  EXPECT_EQ(ves_get_parameter(nullptr, &v), VES_EINVAL);
  EXPECT_EQ(ves_get_parameter("k", nullptr), VES_EINVAL);
  ves::flight::ves_set_api_context(previous);
}

}  // namespace
