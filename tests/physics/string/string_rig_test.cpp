// String engine: conservation, determinism, dump/restore, allocation-free stepping, input
// validation, the Table 2 API, tether cut, thermal hook and E-sail force.
#include "physics/string/string_rig.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <string>

#include "physics/electric/esail_force.hpp"
#include "physics/string/string_test_util.hpp"

// ---- allocation counter (Drake's simulator_limit_malloc_test idea) ----
// The global operator new/delete are replaced as a malloc/free pair; GCC's inliner cannot see
// that and warns about "mismatched" new/free at every inlined delete.
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
namespace {
std::atomic<bool> g_count_allocations{false};
std::atomic<long> g_allocations{0};
}  // namespace
void* operator new(std::size_t n) {
  if (g_count_allocations.load(std::memory_order_relaxed)) g_allocations.fetch_add(1);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace ves {
namespace {

using test::small_rig_params;
using test::state_hash;

std::string message_of(const StringRigParams& p) {
  try {
    StringRig rig(p);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(StringRig, InvalidParametersNameTheOptionValueAndReason) {
  StringRigParams p = small_rig_params();
  p.Np = 1;
  EXPECT_NE(message_of(p).find("Np = 1"), std::string::npos) << message_of(p);
  p = small_rig_params();
  p.CFL = 1.2;
  EXPECT_NE(message_of(p).find("CFL = 1.2"), std::string::npos);
  p = small_rig_params();
  p.endmass = -1.0;
  EXPECT_NE(message_of(p).find("endmass"), std::string::npos);
  EXPECT_NE(message_of(p).find(">= 0"), std::string::npos);
  p = small_rig_params();
  p.rw = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message_of(p).find("rw"), std::string::npos);
  p = small_rig_params();
  p.Npaux = 2;
  EXPECT_NE(message_of(p).find("Npaux"), std::string::npos);
  StringRig rig(small_rig_params());
  EXPECT_THROW(rig.advance_to(std::numeric_limits<double>::infinity()), std::invalid_argument);
  EXPECT_THROW(rig.step(-1.0), std::invalid_argument);
}

TEST(StringRig, BadCommandsReturnCodesAndChangeNothing) {
  StringRig rig(small_rig_params());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(rig.set_reel_speed(7, 0.1, 1.0), command_code::kBadIndex);
  EXPECT_EQ(rig.set_reel_speed(-1, 0.1, 1.0), command_code::kBadIndex);
  EXPECT_EQ(rig.set_reel_speed(0, nan, 1.0), command_code::kInvalid);
  EXPECT_EQ(rig.change_tether_length(0, inf, 1.0), command_code::kInvalid);
  EXPECT_EQ(rig.set_auxreel_speed(0, 0.1, 1.0), command_code::kUnavailable);  // no auxtethers
  EXPECT_EQ(rig.set_extrareel_speed(0, 0.1, 1.0), command_code::kUnavailable);
  EXPECT_EQ(rig.get_auxreel_mode(0), command_code::kUnavailable);
  EXPECT_EQ(rig.set_auxreel_speed(3, 0.1, 1.0), command_code::kBadIndex);
  EXPECT_EQ(rig.set_thrust_scalar(0, nan), command_code::kInvalid);
  EXPECT_EQ(rig.set_thrust_vector(0, Vec3(0, inf, 0)), command_code::kInvalid);
  EXPECT_EQ(rig.set_thrust_vector(3, Vec3::Zero()), command_code::kBadIndex);
  EXPECT_EQ(rig.set_additional_force(nan), command_code::kInvalid);
  EXPECT_EQ(rig.cut_tether(99), command_code::kBadIndex);
  EXPECT_TRUE(std::isnan(rig.get_tension(5)));
  EXPECT_TRUE(std::isnan(rig.get_tether_outlet_length(-2)));
  EXPECT_EQ(rig.get_reel_mode(3), command_code::kBadIndex);
  Vec3 u(1, 1, 1);
  EXPECT_EQ(rig.get_tether_tip_direction(3, u), command_code::kBadIndex);
  EXPECT_EQ(u, Vec3::Zero());
  // Clamping follows the set_resistance convention: 1 too large, 2 too small.
  EXPECT_EQ(rig.set_reel_speed(0, 10.0, 1.0), command_code::kClamped);
  EXPECT_EQ(rig.set_reel_speed(1, -10.0, 1.0), command_code::kTooSmall);
  const std::uint64_t h0 = state_hash(rig);
  EXPECT_EQ(rig.set_reel_speed(0, nan, 0.0), command_code::kInvalid);
  EXPECT_EQ(state_hash(rig), h0);
}

TEST(StringRig, Table2ReadsAtTheStart) {
  StringRig rig(small_rig_params());
  Vec3 tip, root;
  ASSERT_EQ(rig.get_tether_tip_direction(1, tip), 0);
  ASSERT_EQ(rig.get_tether_root_direction(1, root), 0);
  const double phi = 2.0 * 3.14159265358979323846 / 3.0;
  EXPECT_NEAR(tip.dot(Vec3(0, std::cos(phi), std::sin(phi))), 1.0, 1e-12);
  EXPECT_NEAR(root.dot(tip), 1.0, 1e-12);
  EXPECT_EQ(rig.get_tether_outlet_length(0), 2000.0);
  EXPECT_EQ(rig.get_tether_remaining_length(0), 1000.0);  // reel_stored_init
  EXPECT_EQ(rig.get_reel_mode(0), 1);
  EXPECT_EQ(rig.get_reel_command_timeremain(0), 0.0);
  EXPECT_GT(rig.get_tension(0), rig.get_tip_tension(0));
  EXPECT_EQ(rig.get_time(), 0.0);
}

TEST(StringRig, MassConservedToRoundOffWhileReelingOutAndIn) {
  StringRigParams p = small_rig_params();
  p.auxtethers = true;
  p.extratethers = true;
  StringRig rig(p);
  const double m0 = rig.total_mass();
  for (int w = 0; w < p.Nw; ++w) {
    rig.set_reel_speed(w, 0.1, 5.0);
    rig.set_auxreel_speed(w, -0.1, 5.0);
    rig.set_extrareel_speed(w, 0.1, 5.0);
  }
  rig.advance_to(100.0);
  EXPECT_NEAR(rig.total_mass() / m0 - 1.0, 0.0, 1e-14);
  EXPECT_GT(rig.get_tether_outlet_length(0), 2009.0);
  EXPECT_LT(rig.get_auxtether_outlet_length(0),
            rig.string_info(rig.aux_string(0)).initial_length_m);
  for (int w = 0; w < p.Nw; ++w) rig.set_reel_speed(w, -0.1, 5.0);
  rig.advance_to(300.0);
  EXPECT_LT(rig.get_tether_outlet_length(0), 2000.0);
  EXPECT_NEAR(rig.total_mass() / m0 - 1.0, 0.0, 1e-14);
  // The deployed mass is lambda times the outlet length, the rest is on the reels.
  const StringInfo& si = rig.string_info(0);
  double m_nodes = 0.0;
  for (int k = 1; k < si.n_nodes - 1; ++k)
    m_nodes += rig.state().mass_kg[size_t(si.first_node + k)];
  EXPECT_NEAR(
      m_nodes,
      si.lambda_kg_per_m * rig.get_tether_outlet_length(0) * (si.n_nodes - 2) / (si.n_nodes - 1),
      1e-15);
}

TEST(StringRig, MomentumChangesByExactlyTheImpulseOfThrustersAndAdditionalForce) {
  StringRigParams p = small_rig_params();
  StringRig rig(p);
  const Vec3 P0 = rig.total_momentum();
  const double dFds = 2e-6;  // [N/m]
  rig.set_additional_force(dFds);
  rig.set_thrust_vector(0, Vec3(1e-3, 0, 0));
  rig.set_thrust_vector(2, Vec3(0, -5e-4, 2e-4));
  // Reeling at the same time (0.1 m/s reached in 5 s) must not upset the momentum balance.
  rig.set_reel_speed(2, 0.1, 5.0);
  rig.step(1e-12);  // forces with the new commands (the first half kick used the old ones)
  const Vec3 P1 = rig.total_momentum();
  const double t1 = rig.get_time();
  const double T = 150.0;
  rig.advance_to(T);
  const Vec3 dP = rig.total_momentum() - P1;
  // Exact impulse: constant thrusters, and dFds times the integral of the deployed length
  // (6000 m plus the reel profile 0.01 t^2 for t < 5 s, then 0.25 + 0.1 (t - 5)).
  const double extra_length_integral = 0.01 * 125.0 / 3.0 + 0.25 * 145.0 + 0.05 * 145.0 * 145.0;
  const Vec3 J(1e-3 * (T - t1), -5e-4 * (T - t1),
               2e-4 * (T - t1) + dFds * (6000.0 * (T - t1) + extra_length_integral));
  EXPECT_NEAR(dP.x(), J.x(), 1e-12);
  EXPECT_NEAR(dP.y(), J.y(), 1e-12);
  EXPECT_NEAR(dP.z() / J.z(), 1.0, 1e-6);  // the reel ramp integral is sampled at the steps
  EXPECT_LT((rig.total_momentum() - P0 - rig.state().impulse_total_Ns).norm(), 1e-12);
  EXPECT_NEAR(rig.observables().delta_v_m_per_s.x(), 1e-3 * T / rig.total_mass(), 1e-12);
  // A scalar thruster along the rotation: momentum still changes by the recorded impulse.
  StringRig spin(p);
  const Vec3 Q0 = spin.total_momentum();
  spin.set_thrust_scalar(1, 2e-3);
  spin.advance_to(100.0);
  const Vec3 Jq = spin.state().impulse_total_Ns;
  EXPECT_GT(Jq.norm(), 0.5 * 2e-3 * 100.0);
  EXPECT_LT((spin.total_momentum() - Q0 - Jq).norm(), 1e-12);
  EXPECT_NEAR(Jq.x(), 0.0, 1e-3 * Jq.norm());  // perpendicular to the spin axis
}

TEST(StringRig, AngularMomentumAboutCentreOfMassConservedWithoutExternalForce) {
  StringRigParams p = small_rig_params();
  p.material_damping = 0.0;
  p.auxtethers = true;
  p.extratethers = true;
  StringRig rig(p);
  // Perturb the rig (out of plane and in plane) so that it is not a stationary state.
  StringRigState& s = rig.mutable_state();
  for (size_t i = 0; i < s.vx.size(); ++i) s.vx[i] += 0.01 * std::sin(0.05 * double(i));
  const Vec3 L0 = rig.angular_momentum_cm();
  const double E0 = rig.kinetic_energy() + rig.elastic_energy();
  rig.advance_to(300.0);
  const Vec3 L1 = rig.angular_momentum_cm();
  EXPECT_LT((L1 - L0).norm() / L0.norm(), 1e-12);
  (void)E0;
  // Without damping (and without the slack/taut switching of the auxtethers) the symplectic
  // scheme keeps the energy to O(dt^2), with no drift.
  StringRigParams q = small_rig_params();
  q.material_damping = 0.0;
  q.extratethers = true;
  StringRig taut(q);
  StringRigState& ts = taut.mutable_state();
  for (size_t i = 0; i < ts.vx.size(); ++i) ts.vx[i] += 0.01 * std::sin(0.05 * double(i));
  const double Et0 = taut.kinetic_energy() + taut.elastic_energy();
  taut.advance_to(300.0);
  EXPECT_NEAR((taut.kinetic_energy() + taut.elastic_energy()) / Et0 - 1.0, 0.0, 1e-6);
  // With material damping the forces are still central: L still conserved.
  p.material_damping = 0.05;
  StringRig damped(p);
  const Vec3 Ld0 = damped.angular_momentum_cm();
  damped.mutable_state().vx = rig.state().vx;
  damped.advance_to(300.0);
  EXPECT_LT((damped.angular_momentum_cm() - Ld0).norm() / Ld0.norm(), 1e-3);
}

StringRigParams busy_rig() {
  StringRigParams p = small_rig_params();
  p.Nw = 6;
  p.auxtethers = true;
  p.extratethers = true;
  p.nSW = 7.3e6;  // E-sail force on
  p.t_forced_spinup = 50.0;
  return p;
}

void exercise(StringRig& rig) {
  rig.set_reel_speed(0, 0.1, 3.0);
  rig.change_tether_length(3, -5.0, 40.0);
  rig.set_auxreel_speed(1, 0.05, 1.0);
  rig.set_thrust_scalar(2, 1e-3);
  rig.set_additional_force(1e-7);
  rig.advance_to(2.0);
  rig.cut_tether(4);
  rig.advance_to(4.0);
}

TEST(StringRig, BitwiseIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  StringRigParams p = busy_rig();
  p.omp_min_nodes = 0;  // always use the threads
  omp_set_num_threads(1);
  StringRig a(p);
  exercise(a);
  omp_set_num_threads(2);
  StringRig b(p);
  exercise(b);
  omp_set_num_threads(saved);
  EXPECT_EQ(state_hash(a), state_hash(b));
  EXPECT_EQ(a.state().x, b.state().x);
  EXPECT_EQ(a.state().vz, b.state().vz);
}

// The serial path (rigs below omp_min_nodes: no OpenMP constructs) and the parallel region
// (per-string reels, kicks, drifts and forces on the threads) run the same operations per string:
// bitwise the same results, with reeling, aux/extra tethers, thrusters and a cut.
TEST(StringRig, SerialPathAndParallelRegionAreBitwiseIdentical) {
  const int saved = omp_get_max_threads();
  StringRigParams p = busy_rig();
  p.omp_min_nodes = 1L << 40;  // never use the threads
  StringRig serial(p);
  exercise(serial);
  p.omp_min_nodes = 0;
  omp_set_num_threads(2);
  StringRig parallel(p);
  exercise(parallel);
  omp_set_num_threads(saved);
  EXPECT_EQ(state_hash(serial), state_hash(parallel));
  EXPECT_EQ(serial.state().x, parallel.state().x);
  EXPECT_EQ(serial.state().vy, parallel.state().vy);
}

TEST(StringRig, CopiedAndRestoredStatesContinueBitwiseIdentically) {
  StringRig a(busy_rig());
  a.set_reel_speed(0, 0.1, 3.0);
  a.advance_to(10.0);
  StringRig copy = a;  // the engine is copyable
  StringRig fresh(busy_rig());
  fresh.restore_state(a.state());
  for (StringRig* r : {&a, &copy, &fresh}) {
    r->set_thrust_vector(1, Vec3(0, 0, 1e-3));
    r->advance_to(25.0);
  }
  EXPECT_EQ(state_hash(a), state_hash(copy));
  EXPECT_EQ(state_hash(a), state_hash(fresh));
  // A state of another topology is refused.
  StringRig other(small_rig_params());
  EXPECT_THROW(other.restore_state(a.state()), std::invalid_argument);
}

TEST(StringRig, NoHeapAllocationInsideTheStepLoop) {
  for (long min_nodes : {1L << 40, 0L}) {  // serial path, then the OpenMP path
    StringRigParams p = busy_rig();
    p.omp_min_nodes = min_nodes;
    StringRig rig(p);
    rig.set_reel_speed(0, 0.1, 3.0);
    rig.advance_to(1.0);  // warm up (OpenMP thread pool)
    g_allocations = 0;
    g_count_allocations = true;
    const long steps = rig.advance_to(2.5);
    g_count_allocations = false;
    EXPECT_GT(steps, 40);
    EXPECT_EQ(g_allocations.load(), 0) << "omp_min_nodes " << min_nodes;
  }
}

TEST(StringRig, CutTetherFliesOffOrIsHeldByAuxtethers) {
  StringRigParams p = small_rig_params();
  p.Nw = 4;
  StringRig rig(p);
  const double tension_other = rig.get_tension(2);
  const Vec3 P0 = rig.total_momentum();
  ASSERT_EQ(rig.cut_tether(0), command_code::kOk);
  EXPECT_EQ(rig.cut_tether(0), command_code::kUnavailable);
  EXPECT_TRUE(rig.tether_cut(0));
  EXPECT_EQ(rig.set_reel_speed(0, 0.1, 1.0), command_code::kUnavailable);
  rig.advance_to(200.0);
  // Free flight: the cut tether's root moves away at about the tip speed Omega L.
  const double root_distance = (rig.node_position(0, 0) - rig.point_position(0)).norm();
  const double v_tip = 2.0 * 3.14159265358979323846 / 600.0 * 2000.0;
  EXPECT_GT(root_distance, 0.3 * v_tip * 200.0);
  EXPECT_EQ(rig.get_tension(0), 0.0);
  EXPECT_EQ(rig.get_tether_outlet_length(0), 0.0);
  // The opposite tether goes on; the spacecraft recoils a little, momentum is conserved.
  EXPECT_NEAR(rig.get_tension(2) / tension_other, 1.0, 0.05);
  EXPECT_LT((rig.total_momentum() - P0).norm(), 1e-12);
  // Its Remote Unit flies off too.
  rig.advance_to(600.0);
  EXPECT_GT((rig.point_position(1) - rig.point_position(0)).norm(), 10000.0);
  // With auxtethers the Remote Unit stays held by its neighbours: at most one auxtether length
  // (pi L / 2) beyond a neighbour on the circle of radius L.
  p.auxtethers = true;
  StringRig held(p);
  held.cut_tether(0);
  const Vec3 Ph = held.total_momentum();
  double max_distance = 0.0;
  for (double t = 20.0; t <= 600.0; t += 20.0) {
    held.advance_to(t);
    max_distance = std::max(max_distance, (held.point_position(1) - held.point_position(0)).norm());
  }
  EXPECT_LT(max_distance, 2000.0 * (1.0 + 3.14159265358979323846 / 2.0) * 1.01);
  EXPECT_GT(max_distance, 1990.0);
  EXPECT_LT((held.total_momentum() - Ph).norm(), 1e-12);
}

// A cut at arc length s (fault tether_cut W S): the remaining length is the grid node's arc
// length, mass and momentum are conserved at the cut and after it, the outer part with its
// Remote Unit flies off with its own momentum (no external force acts on it), the inner part
// stays on the stopped reel.
TEST(StringRig, CutAtArcLengthConservesMassAndMomentum) {
  StringRigParams p = small_rig_params();
  p.Nw = 4;
  StringRig rig(p);
  rig.advance_to(50.0);
  const StringInfo& si = rig.string_info(1);
  const double ds = rig.state().length_m[1] / (si.n_nodes - 1);
  const double mass0 = rig.total_mass();
  const Vec3 P0 = rig.total_momentum();
  // The outer part: nodes j+1 .. n-2 and the Remote Unit (point 2) with the tip node's cell.
  const int j = 4;
  const auto outer_momentum = [&]() {
    Vec3 P = rig.point_mass(2) * rig.point_velocity(2);
    for (int k = j + 1; k < si.n_nodes - 1; ++k)
      P += rig.state().mass_kg[size_t(si.first_node + k)] * rig.node_velocity(1, k);
    return P;
  };
  EXPECT_EQ(rig.cut_tether_at(1, 1e9), command_code::kInvalid);  // beyond the tip
  EXPECT_EQ(rig.cut_tether_at(1, std::nan("")), command_code::kInvalid);
  ASSERT_EQ(rig.cut_tether_at(1, (j + 0.3) * ds), command_code::kOk);  // nearest node: j
  EXPECT_EQ(rig.cut_tether_at(1, 500.0), command_code::kUnavailable);
  EXPECT_TRUE(rig.tether_cut(1));
  EXPECT_DOUBLE_EQ(rig.cut_position_m(1), j * ds);
  EXPECT_DOUBLE_EQ(rig.get_tether_outlet_length(1), j * ds);
  EXPECT_EQ(rig.set_reel_speed(1, 0.05, 0.0), command_code::kUnavailable);
  EXPECT_EQ(rig.total_mass(), mass0);
  EXPECT_EQ(rig.total_momentum(), P0);  // nothing moved at the cut
  const Vec3 P_outer = outer_momentum();
  rig.advance_to(250.0);
  EXPECT_LT((rig.total_momentum() - P0).norm(), 1e-12 * (1.0 + P0.norm()));
  EXPECT_NEAR(rig.total_mass(), mass0, 1e-12 * mass0);
  // The free part's momentum changes only by round-off: it is cut off from the rest.
  EXPECT_LT((outer_momentum() - P_outer).norm(), 1e-9 * P_outer.norm() + 1e-12);
  EXPECT_EQ(rig.state().tension_N[size_t(si.first_node + j)], 0.0);
  // The Remote Unit flies away.
  EXPECT_GT((rig.point_position(2) - rig.point_position(0)).norm(), 2000.0 + 500.0);
}

TEST(StringRig, LostRemoteUnitAndStrandBreak) {
  StringRigParams p = small_rig_params();
  StringRig rig(p);
  rig.advance_to(20.0);
  const double tension0 = rig.get_tension(0);
  Vec3 u;
  ASSERT_EQ(rig.lose_remote_unit(0), command_code::kOk);
  EXPECT_TRUE(rig.remote_unit_lost(0));
  EXPECT_EQ(rig.get_tether_tip_direction(0, u), command_code::kUnavailable);
  rig.advance_to(200.0);
  // Without the Remote Unit's centrifugal pull the root tension falls to the tether's own.
  EXPECT_LT(rig.get_tension(0), 0.8 * tension0);
  // A strand break halving EA halves every tension at the same stretch (one short step after
  // the break, from the same state).
  StringRig a(p), b(p);
  a.advance_to(100.0);
  b.restore_state(a.state());
  ASSERT_EQ(b.scale_tether_ea(1, 0.5), command_code::kOk);
  EXPECT_EQ(b.scale_tether_ea(1, 0.0), command_code::kInvalid);
  a.step(1e-3);
  b.step(1e-3);
  const StringInfo& si = a.string_info(1);
  for (int k = 0; k + 1 < si.n_nodes; ++k) {
    const size_t i = size_t(si.first_node + k);
    EXPECT_NEAR(b.state().tension_N[i] / a.state().tension_N[i], 0.5, 1e-3) << k;
  }
  EXPECT_EQ(b.get_tension(0), a.get_tension(0));  // the other tethers are intact
}

TEST(StringRig, TemperatureSetsTheRestLength) {
  StringRigParams p = small_rig_params();
  p.spinperiod = 1e12;  // practically no spin: no tension
  StringRig rig(p);
  const StringInfo& si = rig.string_info(0);
  // Straight, unstretched tether: cooling by 100 K strains it by alpha dT / (1 - alpha dT).
  std::vector<double> T(size_t(si.n_nodes), p.thermal_T_ref - 100.0);
  ASSERT_EQ(rig.set_string_temperature(0, T.data(), si.n_nodes), command_code::kOk);
  rig.step(1e-9);
  const double a_dT = p.thermal_expansion * 100.0;
  EXPECT_NEAR(rig.get_tension(0) / (si.EA_N * (1.0 / (1.0 - a_dT) - 1.0)), 1.0, 1e-6);
  // Heating makes it slack (tethers cannot push).
  std::fill(T.begin(), T.end(), p.thermal_T_ref + 100.0);
  ASSERT_EQ(rig.set_string_temperature(0, T.data(), si.n_nodes), command_code::kOk);
  rig.step(1e-9);
  EXPECT_EQ(rig.get_tension(0), 0.0);
  T[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(rig.set_string_temperature(0, T.data(), si.n_nodes), command_code::kInvalid);
  EXPECT_EQ(rig.set_string_temperature(0, T.data(), 3), command_code::kInvalid);
  EXPECT_EQ(rig.set_string_temperature(0, nullptr, si.n_nodes), command_code::kInvalid);
  EXPECT_EQ(rig.set_string_temperature(rig.string_count(), T.data(), si.n_nodes),
            command_code::kBadIndex);
}

TEST(StringRig, SlowHeatingLengthensTheSpinningTetherByAlphaDeltaTL) {
  // tests/validation/REFERENCES.md: 100 K on 20 km with alpha 2.31e-5 gives 46.2 m.
  StringRigParams p;
  p.Nw = 2;
  p.Np = 20;
  p.t_forced_spinup = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  p.material_damping = 0.05;
  StringRig rig(p);
  const double r0 = rig.point_position(1).norm() - rig.point_position(0).norm();
  const StringInfo& si = rig.string_info(0);
  const double ramp = 1500.0;
  for (double t = 10.0; t <= ramp + 500.0; t += 10.0) {
    const double x = std::min(1.0, t / ramp);
    const double dT = 100.0 * x * x * (3.0 - 2.0 * x);
    std::vector<double> T(size_t(si.n_nodes), p.thermal_T_ref + dT);
    for (int s = 0; s < 2; ++s) rig.set_string_temperature(s, T.data(), si.n_nodes);
    rig.advance_to(t);
  }
  const double r1 = (rig.point_position(1) - rig.point_position(0)).norm();
  EXPECT_NEAR((r1 - r0) / 46.2, 1.0, 0.01) << "tip radius change " << r1 - r0 << " m";
}

TEST(StringRig, EsailForceOnAStraightTetherAcrossTheWind) {
  // tests/validation/REFERENCES.md: 453.7 nN/m at n = 7.3e6, v = 400 km/s, V0 = 20 kV.
  StringRigParams p = small_rig_params();
  p.Nw = 1;
  p.spinperiod = 1e12;
  p.nSW = 7.3e6;
  StringRig rig(p);
  rig.step(1e-9);
  const Vec3 F = rig.observables().thrust_N;
  EXPECT_NEAR(F.x() / (453.7e-9 * 2000.0), 1.0, 1e-4);
  EXPECT_NEAR(F.y(), 0.0, 1e-15);
  // Turned wind (SWangle 90 deg: along +y, i.e. along the tether): no force on a radial tether
  // at 0 deg from +y.
  p.SWangle = 90.0;
  StringRig along(p);
  along.step(1e-9);
  EXPECT_LT(along.observables().thrust_N.norm(), 1e-9 * 453.7e-9 * 2000.0);
}

TEST(StringRig, ForcedSpinUpReachesTheSpinPeriod) {
  StringRigParams p;
  p.Nw = 4;
  p.Np = 15;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  StringRig rig(p);          // 20 km tethers, 480 s spin-up to 2500 s period
  rig.advance_to(p.t_forced_spinup);
  rig.advance_to(p.t_forced_spinup + 2.0 * p.spinperiod + 100.0);
  const RigObservables o = rig.observables();
  // The tether stretch (strain ~4e-4) makes the rig slightly slower than prescribed.
  EXPECT_NEAR(o.spin_period_s / p.spinperiod, 1.0, 0.005) << o.spin_period_s;
  EXPECT_NEAR(2.0 * 3.14159265358979323846 / o.spin_rate_rad_per_s / p.spinperiod, 1.0, 0.01);
  EXPECT_GT(rig.get_tension(0), 0.0);
  // The spacecraft body was dragged along by the root torques: it spins about +x too.
  EXPECT_GT(o.sc_omega_rad_per_s.x(), 0.0);
  EXPECT_NEAR(o.sc_attitude.norm(), 1.0, 1e-12);
}

TEST(StringRig, AuxAndExtraReelSpeedsUseTheLengthRatio) {
  StringRigParams p = small_rig_params();
  p.auxtethers = true;
  p.extratethers = true;
  StringRig rig(p);
  const double f_aux = rig.string_info(rig.aux_string(0)).initial_length_m / p.L0init;
  const double f_extra = rig.string_info(rig.extra_string(2)).initial_length_m / p.L0init;
  EXPECT_NEAR(f_aux, 2.0 * 3.14159265358979323846 / 3.0, 1e-12);
  EXPECT_NEAR(f_extra, 0.5, 1e-15);
  EXPECT_EQ(rig.set_auxreel_speed(0, 0.05, 1.0), command_code::kOk);
  EXPECT_EQ(rig.set_extrareel_speed(2, 0.05, 1.0), command_code::kOk);
  EXPECT_EQ(rig.get_auxreel_mode(0), 3);
  rig.advance_to(20.0);
  EXPECT_EQ(rig.get_auxreel_mode(0), 2);
  EXPECT_EQ(rig.get_extrareel_mode(2), 2);
  const auto& reels = rig.state().reels;
  EXPECT_NEAR(reels[size_t(rig.string_info(rig.aux_string(0)).reel)].state().speed_m_per_s,
              0.05 * f_aux, 1e-15);
  EXPECT_NEAR(reels[size_t(rig.string_info(rig.extra_string(2)).reel)].state().speed_m_per_s,
              0.05 * f_extra, 1e-15);
  // 100 s is too short at the extra reel's limits (0.05 m/s): fastest profile, 201 s.
  EXPECT_EQ(rig.change_extratether_length(1, -10.0, 100.0), command_code::kOk);
  EXPECT_NEAR(
      rig.state().reels[size_t(rig.string_info(rig.extra_string(1)).reel)].command_time_remaining_s(
          rig.get_time()),
      201.0, 1e-9);
  rig.advance_to(230.0);
  EXPECT_NEAR(rig.get_extratether_outlet_length(1), 990.0, 1e-9);
  EXPECT_NEAR(rig.get_extratether_remaining_length(1), 1.5 * 1000.0 - 990.0, 1e-9);
  // Excluded tethers have no reels.
  p.exclude_auxtether1 = true;
  p.exclude_extratether1 = true;
  StringRig ex(p);
  EXPECT_EQ(ex.aux_string(1), -1);
  EXPECT_EQ(ex.set_auxreel_speed(1, 0.05, 1.0), command_code::kUnavailable);
  EXPECT_EQ(ex.set_extrareel_speed(1, 0.05, 1.0), command_code::kUnavailable);
  EXPECT_EQ(ex.string_count(), 3 + 2 + 2);
}

TEST(StringRig, MassOptionsEnterTheRigMass) {
  StringRigParams p = small_rig_params();
  StringRig base(p);
  const double m_base = base.total_mass();
  p.endmass1_factor = 3.0;
  StringRig heavy1(p);
  EXPECT_NEAR(heavy1.total_mass() - m_base, 2.0 * p.endmass, 1e-12);
  p.endmass1_factor = 1.0;
  p.endmassmethod_explicit = false;  // same mass, spread over the outermost segment
  StringRig spread(p);
  EXPECT_NEAR(spread.total_mass(), m_base, 1e-12);
  EXPECT_NEAR(spread.point_mass(1), base.point_mass(1) - 0.5 * p.endmass, 1e-15);
  // Half the Remote Unit mass now spins one segment further in: T_root drops by
  // Omega^2 (M/2) ds.
  const double W = 2.0 * 3.14159265358979323846 / p.spinperiod, ds = p.L0init / (p.Np - 1);
  EXPECT_NEAR((spread.get_tension(0) - (base.get_tension(0) - W * W * 0.5 * p.endmass * ds)) /
                  base.get_tension(0),
              0.0, 1e-3);
  p.endmassmethod_explicit = true;
  p.auxtethers = true;
  p.auxmidmass = 0.05;
  StringRig mid(p);
  p.auxmidmass = 0.0;
  StringRig nomid(p);
  EXPECT_NEAR(mid.total_mass() - nomid.total_mass(), 3 * 0.05, 1e-12);
  // The tether stored on a reel is part of the mass of the point that holds it.
  const StringInfo& si = base.string_info(0);
  EXPECT_NEAR(base.point_mass(0),
              p.scmass + 3 * si.lambda_kg_per_m * (0.5 * 2000.0 + 2000.0 / (2 * (si.n_nodes - 1))),
              1e-12);
}

TEST(StringRig, SpinPeriodIsReportedOnlyForWholeRevolutions) {
  // Regression: a tip phase that jittered about a multiple of 2 pi right after the start used
  // to be counted as a revolution of one step (a 0.1 s "spin period").
  StringRigParams p = test::small_rig_params();  // starts in steady spin, 600 s period
  StringRig rig(p);
  rig.advance_to(0.5 * p.spinperiod);
  EXPECT_EQ(rig.observables().spin_period_s, 0.0) << "no revolution completed yet";
  rig.advance_to(1.2 * p.spinperiod);
  EXPECT_NEAR(rig.observables().spin_period_s / p.spinperiod, 1.0, 0.005);
  rig.advance_to(2.3 * p.spinperiod);
  EXPECT_NEAR(rig.observables().spin_period_s / p.spinperiod, 1.0, 0.005);

  // Spun up from rest: nothing until one whole revolution at speed has been timed.
  StringRigParams q = p;
  q.t_forced_spinup = 200.0;
  StringRig spun(q);
  for (double t = 1.0; t < 0.9 * q.spinperiod; t += 1.0) {
    spun.advance_to(t);
    ASSERT_EQ(spun.observables().spin_period_s, 0.0) << "at t = " << t;
  }
}

TEST(StringRig, PositiveScalarThrustSpinsTheRigUp) {
  // Table 2 set_thrust_scalar: a positive thrust acts along the Remote Unit's direction of
  // rotation, so it adds angular momentum in the sense of the spin (+x).
  StringRigParams p = test::small_rig_params();
  StringRig up(p), down(p), free_rig(p);
  for (int w = 0; w < p.Nw; ++w) {
    ASSERT_EQ(up.set_thrust_scalar(w, 1e-3), 0);
    ASSERT_EQ(down.set_thrust_scalar(w, -1e-3), 0);
  }
  const double t_end = 60.0;
  up.advance_to(t_end);
  down.advance_to(t_end);
  free_rig.advance_to(t_end);
  const double L0 = free_rig.angular_momentum_cm().x();
  ASSERT_GT(L0, 0.0) << "the rig spins about +x";
  // Torque per tether about the CM ~ F * L (the tip at ~2 km): dL ~ Nw F L t.
  const double expected = p.Nw * 1e-3 * p.L0init * t_end;
  EXPECT_NEAR(up.angular_momentum_cm().x() - L0, expected, 0.05 * expected);
  EXPECT_NEAR(L0 - down.angular_momentum_cm().x(), expected, 0.05 * expected);
}
}  // namespace
}  // namespace ves
