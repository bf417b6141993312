// The Maxwell-element approximation of rate-independent damping (hysteresis.hpp): the loss
// factor K''/K' is flat = eta over the band of periods, falls off outside it, and bad
// arguments are rejected with a clear message.
#include "physics/bodies/hysteresis.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/bodies/model_error.hpp"

namespace {

constexpr double kTwoPi = 6.283185307179586;

TEST(Hysteresis, LossFactorIsFlatOverTheBand) {
  for (double eta : {0.005, 0.02, 0.1, 0.3}) {
    SCOPED_TRACE(eta);
    const ves::MaxwellSpectrum s = ves::fit_constant_loss_spectrum(eta, 0.5, 600.0, "test");
    ASSERT_GE(s.size(), 8u);
    double lo = 1e300, hi = -1e300;
    for (double period = 0.5; period <= 600.0 * 1.0001; period *= 1.05) {
      const double q = ves::loss_factor(s, kTwoPi / period);
      lo = std::min(lo, q);
      hi = std::max(hi, q);
    }
    // Measured: within +-0.8 % for eta <= 0.1, +-1.5 % at eta = 0.3.
    const double tol = eta <= 0.1 ? 0.01 : 0.02;
    EXPECT_NEAR(lo / eta, 1.0, tol);
    EXPECT_NEAR(hi / eta, 1.0, tol);
    for (double w : s.relative_stiffness) EXPECT_GT(w, 0.0);
  }
}

TEST(Hysteresis, LossFallsOffOutsideTheBand) {
  const ves::MaxwellSpectrum s = ves::fit_constant_loss_spectrum(0.05, 1.0, 100.0, "test");
  // Two decades beyond either end of the band the damping is mostly gone.
  EXPECT_LT(ves::loss_factor(s, kTwoPi / 1e4), 0.3 * 0.05);
  EXPECT_LT(ves::loss_factor(s, kTwoPi / 1e-2), 0.3 * 0.05);
}

TEST(Hysteresis, StaticStiffnessIsTheSpringConstant) {
  const ves::MaxwellSpectrum s = ves::fit_constant_loss_spectrum(0.05, 1.0, 100.0, "test");
  double storage = 0.0, loss = 0.0;
  ves::complex_stiffness(s, 1e-9, &storage, &loss);
  EXPECT_NEAR(storage, 1.0, 1e-9);
  EXPECT_NEAR(loss, 0.0, 1e-6);
}

TEST(Hysteresis, BadArgumentsAreNamed) {
  EXPECT_THROW(ves::fit_constant_loss_spectrum(0.0, 1.0, 10.0, "f"), ves::ModelError);
  EXPECT_THROW(ves::fit_constant_loss_spectrum(1.5, 1.0, 10.0, "f"), ves::ModelError);
  // Too large a loss factor over a wide band has no positive-weight Maxwell fit.
  EXPECT_THROW(ves::fit_constant_loss_spectrum(0.9, 0.5, 600.0, "f"), ves::ModelError);
  EXPECT_THROW(ves::fit_constant_loss_spectrum(0.1, 10.0, 10.0, "f"), ves::ModelError);
  EXPECT_THROW(ves::fit_constant_loss_spectrum(0.1, -1.0, 10.0, "f"), ves::ModelError);
  EXPECT_THROW(ves::fit_constant_loss_spectrum(NAN, 1.0, 10.0, "f"), ves::ModelError);
  try {
    ves::fit_constant_loss_spectrum(0.1, 1.0, 0.5, "define_interaction_force");
    FAIL();
  } catch (const ves::ModelError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("define_interaction_force"), std::string::npos) << m;
    EXPECT_NE(m.find("longest_rateindependent_period"), std::string::npos) << m;
  }
}

}  // namespace
