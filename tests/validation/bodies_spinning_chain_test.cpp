// Validation: a chain of N equal, equally spaced beads on stiff springs from a fixed (very
// heavy) hub, spinning in the x-y plane at Omega. Its out-of-plane modes have frequencies
// sqrt(k (2k - 1)) Omega = 1, 2.44949, 3.87298 Omega (tests/validation/REFERENCES.md, 1e-3; exact
// for a chain of equal beads). Each mode shape (eigenvector of the discrete problem) is excited
// with a small out-of-plane perturbation and its frequency measured from zero crossings.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "physics/bodies/bodies_engine.hpp"

namespace {

using ves::Vec3;

constexpr int kBeads = 10;
constexpr double kBeadMass = 1.0, kSpacing = 1.0, kOmega = 1.0;

// T_j, the tension of the segment from bead j-1 to bead j (bead 0 is the hub), in equilibrium:
// the centrifugal force of the beads outboard of it, m Omega^2 a sum_{i>=j} i.
double tension(int j) {
  double s = 0.0;
  for (int i = j; i <= kBeads; ++i) s += i;
  return kBeadMass * kOmega * kOmega * kSpacing * s;
}

// Out-of-plane stiffness matrix / (m Omega^2): z'' = -Omega^2 K z.
Eigen::MatrixXd out_of_plane_matrix() {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(kBeads, kBeads);
  for (int j = 1; j <= kBeads; ++j) {
    const double t_in = tension(j) / (kBeadMass * kOmega * kOmega * kSpacing);
    const double t_out =
        j < kBeads ? tension(j + 1) / (kBeadMass * kOmega * kOmega * kSpacing) : 0.0;
    k(j - 1, j - 1) = t_in + t_out;
    if (j < kBeads) k(j - 1, j) = k(j, j - 1) = -t_out;
  }
  return k;
}

TEST(BodiesValidation, DiscreteChainSpectrumIsExactlyKTimes2KMinus1) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(out_of_plane_matrix());
  for (int k = 1; k <= kBeads; ++k)
    EXPECT_NEAR(eig.eigenvalues()(k - 1), k * (2.0 * k - 1.0), 1e-9 * k * k);
}

double measure_mode(int mode) {
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(out_of_plane_matrix());
  const Eigen::VectorXd shape = eig.eigenvectors().col(mode - 1);
  const double expected = std::sqrt(mode * (2.0 * mode - 1.0)) * kOmega;
  const double period = 2.0 * 3.141592653589793 / expected;
  const double spring = 1e5;  // stiff: k a / T_1 ~ 2000
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-10;
  p.eps_abs = 1e-12;
  p.dt = period / 64.0;
  e.set_params(p);
  ves::BodyProperties hub;
  hub.mass = 1e15;  // fixed hub
  std::vector<ves::BodyHandle> b{e.create_body("pointmass", hub)};
  const double eps = 1e-6 * kSpacing / shape.cwiseAbs().maxCoeff();
  for (int j = 1; j <= kBeads; ++j) {
    ves::BodyProperties bead;
    bead.mass = kBeadMass;
    bead.rCM = Vec3(j * kSpacing, 0.0, eps * shape(j - 1));
    bead.v = Vec3(0.0, kOmega * j * kSpacing, 0.0);
    b.push_back(e.create_body("pointmass", bead));
    ves::InteractionForceProperties f;
    f.springconst = spring;
    f.r0 = kSpacing - tension(j) / spring;  // equilibrium length exactly a
    e.define_interaction_force(b[static_cast<std::size_t>(j - 1)], b[static_cast<std::size_t>(j)],
                               Vec3::Zero(), Vec3::Zero(), f);
  }
  // Zero crossings of the tip's z (cubic through four samples would be overkill: linear
  // interpolation is third-order accurate at the inflection of a cosine).
  std::vector<double> crossings;
  double t_prev = 0.0, z_prev = e.body_data(b.back()).r_m.z();
  while (crossings.size() < 7) {
    e.step();
    const double z = e.body_data(b.back()).r_m.z();
    if ((z_prev > 0.0) != (z > 0.0))
      crossings.push_back(t_prev + (e.time() - t_prev) * z_prev / (z_prev - z));
    t_prev = e.time();
    z_prev = z;
  }
  const double half_periods = static_cast<double>(crossings.size() - 1);
  return 3.141592653589793 * half_periods / (crossings.back() - crossings.front());
}

TEST(BodiesValidation, SpinningChainOutOfPlaneModes) {
  const double ref[3] = {1.0, 2.44949, 3.87298};
  for (int mode = 1; mode <= 3; ++mode) {
    const double w = measure_mode(mode);
    EXPECT_NEAR(w / kOmega / ref[mode - 1], 1.0, 1e-3) << "mode " << mode << ": " << w;
    RecordProperty("mode" + std::to_string(mode), std::to_string(w / kOmega));
  }
}

}  // namespace
