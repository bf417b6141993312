// Reeling: the spin slows as the tethers are reeled out, at the rate that conservation of
// angular momentum predicts, Omega(t) = Omega_0 I(L_0) / I(L(t)) with I(L) = Nw (M L^2 +
// lambda L^3 / 3) (material leaves the reel on the axis, with no angular momentum); it speeds up
// again when they are reeled in. Mass is conserved to round-off and the angular momentum about
// the centre of mass is conserved to the scheme's accuracy (the moving grid is not exactly
// angular-momentum conserving; measured drift is given below).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Window {
  double omega_measured = 0.0, omega_predicted = 0.0;
};

TEST(StringReeling, SpinFollowsAngularMomentumConservation) {
  StringRigParams p;
  p.Nw = 2;
  p.Np = 30;
  p.L0init = 2000.0;
  p.spinperiod = 250.0;
  p.t_forced_spinup = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  p.reel_maxspeed = 0.5;
  p.reel_minspeed = -0.5;
  p.reel_maxacc = 0.01;
  StringRig rig(p);
  const double lambda = rig.string_info(0).lambda_kg_per_m;
  const double M = p.endmass;
  auto inertia = [&](double L) { return p.Nw * (M * L * L + lambda * L * L * L / 3.0); };
  const double omega0 = 2.0 * kPi / p.spinperiod;
  const double I0 = inertia(p.L0init);
  const Vec3 L_ang0 = rig.angular_momentum_cm();
  const double m0 = rig.total_mass();
  // Averages over one spin period of the tip's spin rate and of the prediction.
  auto window = [&](double t_start) {
    Window w;
    const int n = 250;
    for (int i = 1; i <= n; ++i) {
      rig.advance_to(t_start + i * p.spinperiod / n);
      w.omega_measured += rig.observables().spin_rate_rad_per_s / n;
      w.omega_predicted += omega0 * I0 / inertia(rig.get_tether_outlet_length(0)) / n;
    }
    return w;
  };
  for (int w = 0; w < p.Nw; ++w) rig.change_tether_length(w, 400.0, 1000.0);
  rig.advance_to(1000.0);
  EXPECT_EQ(rig.get_reel_mode(0), 1);
  EXPECT_NEAR(rig.get_tether_outlet_length(0), 2400.0, 1e-6);
  const Window out = window(1000.0);
  const double slow_down = 1.0 - out.omega_predicted / omega0;
  EXPECT_GT(slow_down, 0.3);  // a 20 % longer tether spins ~31 % slower
  EXPECT_NEAR(out.omega_measured / out.omega_predicted, 1.0, 0.01)
      << out.omega_measured << " vs " << out.omega_predicted;
  const double drift_out = (rig.angular_momentum_cm() - L_ang0).norm() / L_ang0.norm();
  EXPECT_LT(drift_out, 1e-3);
  EXPECT_NEAR(rig.total_mass() / m0, 1.0, 1e-14);
  // Reel back in to the initial length: the spin returns.
  for (int w = 0; w < p.Nw; ++w) rig.change_tether_length(w, -400.0, 1000.0);
  rig.advance_to(2250.0);
  const Window in = window(2250.0);
  EXPECT_NEAR(rig.get_tether_outlet_length(0), 2000.0, 1e-6);
  EXPECT_NEAR(in.omega_measured / omega0, 1.0, 0.01);
  const double drift_in = (rig.angular_momentum_cm() - L_ang0).norm() / L_ang0.norm();
  EXPECT_LT(drift_in, 1e-3);
  EXPECT_NEAR(rig.total_mass() / m0, 1.0, 1e-14);
  std::printf(
      "reel out 20%%: Omega measured/predicted %.5f (slow-down %.3f); back in: %.5f; "
      "L drift %.2e / %.2e\n",
      out.omega_measured / out.omega_predicted, slow_down, in.omega_measured / omega0, drift_out,
      drift_in);
}

}  // namespace
}  // namespace ves
