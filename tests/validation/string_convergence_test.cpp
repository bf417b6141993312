// Second-order convergence in space and time of a smooth, nonlinear solution: a taut string held
// at both ends, started with a large transverse displacement (so tension and shape couple),
// integrated to a fixed time with Np - 1 = 16, 32, 64 segments and dt proportional to the
// segment length, compared at the common material points with a 256-segment solution.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Positions at the 17 material points s = j L / 16 after time t_end.
std::vector<Vec3> solve(int segments, double t_end, double dt16) {
  StringRigParams p;
  p.Nw = 1;
  p.Np = segments + 1;
  p.L0init = 2000.0;
  p.hoytether_angle = 0.0;
  p.scmass = 1e12;
  p.endmass = 1e12;
  p.spinperiod = 1e15;
  p.t_forced_spinup = 0.0;
  p.material_damping = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  StringRig rig(p);
  StringRigState& s = rig.mutable_state();
  const StringInfo& si = rig.string_info(0);
  const double eps = 1e-3, A = 20.0, L = p.L0init;
  for (int k = 0; k < si.n_nodes; ++k) {
    const size_t i = size_t(si.first_node + k);
    const double xi = static_cast<double>(k) / segments;
    s.y[i] = (1.0 + eps) * xi * L;
    s.z[i] = A * (std::sin(kPi * xi) + 0.5 * std::sin(2.0 * kPi * xi));
    s.x[i] = 0.3 * A * std::sin(3.0 * kPi * xi);
  }
  s.point_r[1] = Vec3(0.0, (1.0 + eps) * L, 0.0);
  rig.step(1e-14);
  const double dt = dt16 * 16.0 / segments;
  const long n = std::lround((t_end - rig.get_time()) / dt);
  for (long i = 0; i < n; ++i) rig.step(dt);
  std::vector<Vec3> out;
  for (int j = 0; j <= 16; ++j) out.push_back(rig.node_position(0, j * segments / 16));
  return out;
}

TEST(StringConvergence, SecondOrderInSpaceAndTime) {
  const double c = std::sqrt(7.2e10 / 2700.0);
  const double dt16 = 0.7 * (2000.0 / 16.0) / c;  // CFL 0.7 at 16 segments
  const double t_end = 400 * dt16;                // ~ a fifth of the transverse period
  const std::vector<Vec3> ref = solve(256, t_end, dt16);
  std::vector<double> err;
  for (int segments : {16, 32, 64}) {
    const std::vector<Vec3> sol = solve(segments, t_end, dt16);
    double e = 0.0;
    for (size_t j = 0; j < ref.size(); ++j) e = std::max(e, (sol[j] - ref[j]).norm());
    err.push_back(e);
  }
  const double order1 = std::log2(err[0] / err[1]), order2 = std::log2(err[1] / err[2]);
  std::printf("max errors %.3e %.3e %.3e m: observed orders %.2f %.2f\n", err[0], err[1], err[2],
              order1, order2);
  EXPECT_GT(order1, 1.7);  // 16 -> 32 is still pre-asymptotic (observed 1.81)
  EXPECT_GT(order2, 1.9);  // observed 2.21
  EXPECT_LT(order1, 2.3);
  EXPECT_LT(order2, 2.5);
}

}  // namespace
}  // namespace ves
