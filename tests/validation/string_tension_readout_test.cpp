// The Table 2 tension reads against the analytic steady spin (tests/validation/REFERENCES.md):
//   T(x) = Omega^2 [M L + lambda (L^2 - x^2) / 2],  x from the hub,
// through get_tension / get_tip_tension / observables() (not the internal arrays), on the small
// rig of the reported run (6 tethers x 8 points, 2 km, spin period 2500 s). Also pins the node
// convention the readers rely on (node 0 = root at the spacecraft, node n-1 = tip at the Remote
// Unit) and that a forced spin-up with the thermal model starts taut, not slack.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

StringRigParams reported_small_rig() {
  StringRigParams p;  // Table 1 defaults otherwise (0.3 kg Remote Units, 2500 s spin period)
  p.Nw = 6;
  p.Np = 8;
  p.L0init = 2000.0;
  p.reel_stored_init = 1000.0;
  p.nSW = 0.0;  // no E-sail force: the pure centrifugal reference
  p.electric_model = false;
  p.thermal_model = false;
  return p;
}

// Discrete steady-spin tension of the root and tip segments of main tether w: the tip segment
// carries the Remote Unit point (with its half cell), the root segment also the n-2 interior
// nodes of mass lambda ds at radii k ds. Continuum limit: Omega^2 [M L + lambda L^2 / 2].
struct SpinTension {
  double root_N, tip_N;
};
SpinTension discrete_spin_tension(const StringRig& rig, int w, double omega) {
  const StringInfo& si = rig.string_info(w);
  const int n = si.n_nodes;
  const double L = rig.params().L0init, lambda = si.lambda_kg_per_m;
  const double m_tip = rig.point_mass(si.tip_point);
  const double tip = omega * omega * m_tip * L;
  const double wire = omega * omega * 0.5 * lambda * L * L * double(n - 2) / double(n - 1);
  return {tip + wire, tip};
}

TEST(StringTensionReadout, NodeZeroIsTheRootAtTheSpacecraft) {
  StringRigParams p = reported_small_rig();
  p.t_forced_spinup = 0.0;
  StringRig rig(p);
  rig.advance_to(50.0);
  for (int w = 0; w < p.Nw; ++w) {
    const StringInfo& si = rig.string_info(w);
    EXPECT_EQ(si.root_point, 0);
    EXPECT_EQ(si.tip_point, 1 + w);
    EXPECT_LT((rig.node_position(w, 0) - rig.point_position(0)).norm(), 1e-9);
    EXPECT_LT((rig.node_position(w, si.n_nodes - 1) - rig.point_position(1 + w)).norm(), 1e-9);
    // The root reader is the segment next to the spacecraft, the tip reader the one at the RU.
    EXPECT_EQ(rig.get_tension(w), rig.state().tension_N[size_t(si.first_node)]);
    EXPECT_EQ(rig.get_tip_tension(w),
              rig.state().tension_N[size_t(si.first_node + si.n_nodes - 2)]);
  }
}

TEST(StringTensionReadout, SteadySpinReadsMatchAnalyticRootAndTip) {
  StringRigParams p = reported_small_rig();
  p.t_forced_spinup = 0.0;
  p.material_damping = 0.0;
  StringRig rig(p);
  const double omega = kTwoPi / p.spinperiod;
  rig.advance_to(600.0);
  const RigObservables ob = rig.observables();
  const StringInfo& si = rig.string_info(0);
  const double L = p.L0init, lambda = si.lambda_kg_per_m;
  const double continuum_root = omega * omega * (p.endmass * L + 0.5 * lambda * L * L);
  for (int w = 0; w < p.Nw; ++w) {
    const SpinTension ref = discrete_spin_tension(rig, w, omega);
    // Stretch (T / EA ~ 3e-5) is the only difference from the discrete rigid-chain value.
    EXPECT_NEAR(rig.get_tension(w) / ref.root_N, 1.0, 2e-4) << "tether " << w;
    EXPECT_NEAR(rig.get_tip_tension(w) / ref.tip_N, 1.0, 2e-4) << "tether " << w;
    EXPECT_EQ(ob.root_tension_N[size_t(w)], rig.get_tension(w));
    EXPECT_EQ(ob.tip_tension_N[size_t(w)], rig.get_tip_tension(w));
    // Root minus tip is the wire's own centrifugal load: pins which end each reader reads.
    const double wire = ref.root_N - ref.tip_N;
    EXPECT_NEAR((rig.get_tension(w) - rig.get_tip_tension(w)) / wire, 1.0, 0.02);
    EXPECT_NEAR(rig.get_tension(w) / continuum_root, 1.0, 0.01);
  }
}

// Mean of the root reads of all tethers over [t0, t1] sampled each second; also the minimum.
struct RootStats {
  double mean_N = 0.0, min_N = 1e300;
};
RootStats root_stats(StringRig& rig, double t0, double t1) {
  RootStats r;
  int n = 0;
  for (double t = t0; t <= t1; t += 1.0) {
    rig.advance_to(t);
    const RigObservables ob = rig.observables();
    for (double T : ob.root_tension_N) r.mean_N += T, r.min_N = std::min(r.min_N, T), ++n;
  }
  r.mean_N /= n;
  return r;
}

TEST(StringTensionReadout, ForcedSpinUpRootReadsSettleOnAnalytic) {
  StringRigParams p = reported_small_rig();  // forced spin-up of 480 s from rest
  StringRig rig(p);
  const double omega = kTwoPi / p.spinperiod;
  const RootStats st = root_stats(rig, 600.0, 1600.0);
  const SpinTension ref = discrete_spin_tension(rig, 0, omega);
  EXPECT_NEAR(st.mean_N / ref.root_N, 1.0, 0.01);
  EXPECT_GT(st.min_N, 0.5 * ref.root_N);  // taut throughout
}

TEST(StringTensionReadout, ThermalForcedSpinUpStartsAtRestLengthAndStaysTaut) {
  StringRigParams p = reported_small_rig();
  p.thermal_model = true;  // warm wire: rest length ~0.25 % above L0init at 1 au
  StringRig rig(p);
  // At t = 0 every main segment spans exactly its thermal rest length (not slack, not stretched).
  for (int w = 0; w < p.Nw; ++w) {
    const StringInfo& si = rig.string_info(w);
    const double ds = rig.state().length_m[size_t(w)] / (si.n_nodes - 1);
    for (int j = 0; j + 1 < si.n_nodes; ++j) {
      const double rest = ds * rig.state().rest_factor[size_t(si.first_node + j)];
      const double chord = (rig.node_position(w, j + 1) - rig.node_position(w, j)).norm();
      EXPECT_GT(rig.state().rest_factor[size_t(si.first_node + j)], 1.001);  // really warm
      EXPECT_NEAR(chord / rest, 1.0, 1e-12) << "tether " << w << " segment " << j;
    }
  }
  const double omega = kTwoPi / p.spinperiod;
  const RootStats st = root_stats(rig, 600.0, 1600.0);
  const SpinTension ref = discrete_spin_tension(rig, 0, omega);
  EXPECT_NEAR(st.mean_N / ref.root_N, 1.0, 0.02);
  EXPECT_GT(st.min_N, 0.5 * ref.root_N);  // before the fix: slack 54 % of the time
}

}  // namespace
}  // namespace ves
