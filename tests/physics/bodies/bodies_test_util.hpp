// Helpers shared by the bodies-engine unit tests: body properties in one line, and an expectation
// that a call throws ves::ModelError with every given fragment in its message.
#pragma once

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "physics/bodies/body_types.hpp"
#include "physics/bodies/model_error.hpp"

namespace ves::test {

inline BodyProperties point(double mass, Vec3 r, Vec3 v = Vec3::Zero()) {
  BodyProperties p;
  p.mass = mass;
  p.rCM = r;
  p.v = v;
  return p;
}

inline BodyProperties box(double mass, Vec3 size, Vec3 r = Vec3::Zero()) {
  BodyProperties p;
  p.mass = mass;
  p.boxsize = size;
  p.rCM = r;
  return p;
}

// Expects a ves::ModelError whose message contains every fragment.
template <typename F>
void expect_error(F&& f, const std::vector<std::string>& fragments) {
  try {
    f();
    ADD_FAILURE() << "no ves::ModelError thrown";
  } catch (const ModelError& e) {
    const std::string m = e.what();
    for (const std::string& s : fragments) EXPECT_NE(m.find(s), std::string::npos) << m;
  }
}

}  // namespace ves::test
