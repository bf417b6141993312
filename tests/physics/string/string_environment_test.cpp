// The string engine coupled to its environment: tether electrodynamics and the electron gun,
// the thermal model with shadow, Coulomb repulsion and reel capacity (docs/string_engine.md,
// "Environment coupling"). References are analytic (formulas written out here) or the model's
// own conservation laws (charge balance).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <memory>
#include <vector>

#include "physics/electric/electron_gun.hpp"
#include "physics/electric/oml_current.hpp"
#include "string_test_util.hpp"

namespace ves {
namespace {

using test::small_rig_params;

constexpr double kPi = 3.14159265358979323846;
constexpr double kSigma = 5.670374419e-8;  // Stefan-Boltzmann [W/m^2/K^4]

// A rig for the electrics: 4 tethers of 20 km (the length matters for the ohmic drop), the
// Table 1 wind, electric model on, thermal off.
StringRigParams electric_rig() {
  StringRigParams p = small_rig_params();
  p.Nw = 4;
  p.Np = 30;
  p.L0init = 20e3;
  p.spinperiod = 2500.0;
  p.reel_stored_init = 5e3;
  p.reel_capacity = 25e3;
  p.reel_min_leader = 1e3;
  p.nSW = 7.3e6;
  p.electric_model = true;
  return p;
}

double total_thrust_x(const StringRig& rig) {
  return rig.observables().thrust_N.x();
}

TEST(StringElectric, ChargeBalanceAndOhmicDropInTheRig) {
  const StringRigParams p = electric_rig();
  StringRig rig(p);
  rig.advance_to(30.0);
  // Gun: 20 kV with the power-limited 20 mA (400 W / 20 kV).
  EXPECT_DOUBLE_EQ(rig.get_gun_voltage(), 20e3);
  EXPECT_NEAR(rig.get_gun_current(), 0.02, 1e-15);
  double sum = 0.0;
  for (int w = 0; w < p.Nw; ++w) sum += rig.get_tether_current(w);
  // Collected = escaping beam = I_gun * clamp((V_gun - V_sc) / dE, 0, 1), dE = 400 eV.
  EXPECT_NEAR(sum / rig.get_collected_current(), 1.0, 1e-12);
  EXPECT_NEAR(rig.get_collected_current() / rig.get_gun_escaping_current(), 1.0, 1e-9);
  const double f_esc = (rig.get_gun_voltage() - rig.get_scpot()) / 400.0;
  EXPECT_NEAR(rig.get_gun_escaping_current() / (0.02 * f_esc), 1.0, 1e-12);
  EXPECT_LT(rig.get_scpot(), rig.get_gun_voltage());
  // OML: one tether collects about e n 2 r_w sqrt(2 e V / m_e) L (ohmic drop ~0.1 %).
  const double a = oml_coefficient_A_per_m_sqrtV(p.nSW, p.rw);
  const double i_ref = a * std::sqrt(rig.get_scpot()) * p.L0init;
  EXPECT_NEAR(rig.get_tether_current(0) / i_ref, 1.0, 2e-3);
  // Root-to-tip drop R' I' L^2 / 2 (issue 4: about 18 V at 20 km), with R_pot = 0.
  const double r_per_m = p.resistivity / (kPi * p.rw * p.rw);
  const double drop_ref = 0.5 * r_per_m * (i_ref / p.L0init) * p.L0init * p.L0init;
  const StringRigState& st = rig.state();
  const int root = rig.string_info(0).first_node, tip = root + p.Np - 1;
  const double drop = st.potential_V[size_t(root)] - st.potential_V[size_t(tip)];
  EXPECT_NEAR(drop / drop_ref, 1.0, 5e-3) << drop << " V vs " << drop_ref << " V";
  EXPECT_GT(drop, 15.0);
  EXPECT_LT(drop, 21.0);
  EXPECT_DOUBLE_EQ(st.potential_V[size_t(root)], rig.get_scpot());  // no potentiometer drop
}

TEST(StringElectric, ThrustFallsWithThePotentiometerDrop) {
  const StringRigParams p = electric_rig();
  StringRig rig0(p), rig1(p);
  rig0.advance_to(20.0);
  rig1.advance_to(20.0);
  const double f0 = total_thrust_x(rig0);
  EXPECT_GT(f0, 0.0);
  // 7e7 Ohm on every tether: drop ~ 70 uA * 7e7 = ~5 kV.
  for (int w = 0; w < p.Nw; ++w) {
    double R = 7e7;
    EXPECT_EQ(rig1.set_resistance(w, R), 0);
  }
  double prev_drop = 0.0;
  for (double t = 40.0; t <= 200.0; t += 40.0) {
    rig0.advance_to(t);
    rig1.advance_to(t);
    const double drop = rig1.get_potdrop(0);
    EXPECT_NEAR(drop / (rig1.get_tether_current(0) * 7e7), 1.0, 1e-12);
    EXPECT_GT(drop, 3e3);
    // The thrust of each rig follows (V - V1) along its tethers: compare the ratio with the
    // ratio of the mean excess potentials.
    auto mean_excess = [&](const StringRig& r) {
      const double v1 = 0.5 * 1.67262192369e-27 * p.vSW * p.vSW / 1.602176634e-19;
      double sum = 0.0;
      const StringRigState& st = r.state();
      for (int k = 0; k + 1 < p.Np; ++k)
        sum += 0.5 * (st.potential_V[size_t(k)] + st.potential_V[size_t(k + 1)]) - v1;
      return sum;
    };
    const double ratio = total_thrust_x(rig1) / total_thrust_x(rig0);
    EXPECT_LT(ratio, 0.8);
    EXPECT_NEAR(ratio / (mean_excess(rig1) / mean_excess(rig0)), 1.0, 0.01) << "t = " << t;
    prev_drop = drop;
  }
  EXPECT_GT(prev_drop, 0.0);
  // Range: the potentiometer clamps to [0, max_resistance] with the Table 2 codes.
  double R = 2e9;
  EXPECT_EQ(rig1.set_resistance(0, R), 1);
  EXPECT_EQ(R, 1e9);
  R = -5.0;
  EXPECT_EQ(rig1.set_resistance(0, R), 2);
  EXPECT_EQ(R, 0.0);
  R = 1.0;
  EXPECT_EQ(rig1.set_resistance(9, R), command_code::kBadIndex);
  R = std::nan("");
  EXPECT_EQ(rig1.set_resistance(0, R), command_code::kInvalid);
  EXPECT_EQ(rig1.get_resistance(0), 0.0);
}

TEST(StringElectric, GunOffMeansNoCurrentNoPotentialNoThrust) {
  StringRig rig(electric_rig());
  rig.advance_to(10.0);
  EXPECT_GT(total_thrust_x(rig), 0.0);
  double I = 0.0, V = 20e3;
  EXPECT_EQ(rig.set_gun_CV(I, V), 0);
  rig.advance_to(11.0);
  EXPECT_EQ(rig.get_scpot(), 0.0);
  for (int w = 0; w < 4; ++w) {
    EXPECT_EQ(rig.get_tether_current(w), 0.0);
    EXPECT_EQ(rig.get_potdrop(w), 0.0);
  }
  for (double v : rig.state().potential_V) EXPECT_EQ(v, 0.0);
  EXPECT_EQ(rig.observables().thrust_N.norm(), 0.0);
}

TEST(StringElectric, GunCommandsAreClampedToTheTable1Limits) {
  StringRig rig(electric_rig());
  double I = 1.0, V = 20e3;  // power limit: 400 W / 20 kV
  EXPECT_EQ(rig.set_gun_CV(I, V), 1);
  EXPECT_NEAR(I, 0.02, 1e-15);
  EXPECT_EQ(V, 20e3);
  I = 0.05, V = 5e4;  // voltage limit 40 kV, then power 400 W / 40 kV
  EXPECT_EQ(rig.set_gun_CV(I, V), 1);
  EXPECT_EQ(V, 4e4);
  EXPECT_NEAR(I, 0.01, 1e-15);
  I = 0.05, V = 1000.0;  // perveance 6e-7 * 1000^1.5 = 19 mA
  EXPECT_EQ(rig.set_gun_CV(I, V), 1);
  EXPECT_NEAR(I, 6e-7 * std::pow(1000.0, 1.5), 1e-15);
  I = 0.001, V = 1000.0;  // allowed
  EXPECT_EQ(rig.set_gun_CV(I, V), 0);
  EXPECT_EQ(rig.get_gun_current(), 0.001);
  I = std::nan(""), V = 1000.0;
  EXPECT_EQ(rig.set_gun_CV(I, V), command_code::kInvalid);
  EXPECT_EQ(rig.get_gun_current(), 0.001);  // unchanged
}

// A wind whose density doubles at t = 15 s.
class StepWind final : public WindProvider {
 public:
  WindSample sample(double t) const override {
    WindSample s;
    s.density_m3 = t < 15.0 ? 7.3e6 : 14.6e6;
    s.velocity_m_per_s = Vec3(400e3, 0.0, 0.0);
    return s;
  }
};

TEST(StringElectric, CircuitsAreSolvedAtTheElectricCadence) {
  StringRigParams p = electric_rig();
  p.electric_dt = 10.0;
  StringRig rig(p, std::make_shared<StepWind>());
  rig.advance_to(16.0);
  const double i_before = rig.get_tether_current(0);
  EXPECT_GT(i_before, 0.0);
  EXPECT_EQ(rig.get_plasma_density(), 14.6e6);
  rig.advance_to(19.9);
  EXPECT_EQ(rig.get_tether_current(0), i_before);  // held until the next solve at 20 s
  rig.advance_to(20.5);
  // Twice the density at (nearly) the same V_sc: about twice the current per tether... but the
  // gun current is fixed, so the balance lowers V_sc and the total stays the escaping beam.
  EXPECT_NE(rig.get_tether_current(0), i_before);
  EXPECT_LT(rig.get_scpot(), rig.get_gun_voltage());
  // A command is applied at the next step, not at the next cadence point.
  double R = 1e8;
  rig.set_resistance(1, R);
  rig.advance_to(21.0);
  EXPECT_GT(rig.get_potdrop(1), 1e3);
}

TEST(StringElectric, CutTetherCarriesNoCurrent) {
  StringRig rig(electric_rig());
  rig.advance_to(5.0);
  EXPECT_EQ(rig.cut_tether(2), command_code::kOk);
  rig.advance_to(6.0);
  EXPECT_EQ(rig.get_tether_current(2), 0.0);
  EXPECT_GT(rig.get_tether_current(1), 0.0);
  double sum = 0.0;
  for (int w = 0; w < 4; ++w) sum += rig.get_tether_current(w);
  EXPECT_NEAR(sum / rig.get_gun_escaping_current(), 1.0, 1e-8);  // balance to 1e-12 V_gun
}

// ---------------------------------------------------------------------------- thermal

// Equilibrium of a wire broadside to the sunlight: T^4 = alpha S / (pi eps sigma r_AU^2).
double broadside_equilibrium(double alpha, double eps, double r_AU) {
  return std::pow(alpha * 1361.0 / (kPi * eps * kSigma * r_AU * r_AU), 0.25);
}

TEST(StringThermal, EquilibriumTemperatureInTheRig) {
  for (double r_AU : {1.0, 2.0}) {
    StringRigParams p = small_rig_params();
    p.thermal_model = true;
    p.r_AU = r_AU;
    p.auxtethers = true;
    p.extratethers = true;
    StringRig rig(p);
    rig.advance_to(100.0);
    const double t_eq = broadside_equilibrium(p.thermal_alpha, p.thermal_epsilon, r_AU);
    for (int s = 0; s < rig.string_count(); ++s) {
      const TemperatureStats t = rig.string_temperature_stats(s);
      EXPECT_NEAR(t.mean_K / t_eq, 1.0, 1e-4) << "string " << s << " r_AU " << r_AU;
      EXPECT_NEAR(t.min_K / t_eq, 1.0, 1e-4);
      EXPECT_NEAR(t.max_K / t_eq, 1.0, 1e-4);
    }
    if (r_AU == 1.0) {
      EXPECT_NEAR(t_eq, 295.65 * std::pow(0.1 / 0.03, 0.25), 0.05);
    }
    // The rest length follows: factor 1 + alpha_th (T - T_ref).
    EXPECT_NEAR(rig.state().rest_factor[0], 1.0 + p.thermal_expansion * (t_eq - p.thermal_T_ref),
                1e-8);
  }
}

// Forced shadow: fully lit before t_shadow_s, dark after (no gravity gradient).
class ForcedShadow final : public PlanetEnvironment {
 public:
  explicit ForcedShadow(double t_shadow_s) : t_shadow_s_(t_shadow_s) {}
  bool has_gravity_gradient() const override { return false; }
  Mat3 gravity_gradient_per_s2(double) const override { return Mat3::Zero(); }
  double illuminated_fraction(double t, const Vec3&) const override {
    return t < t_shadow_s_ ? 1.0 : 0.0;
  }

 private:
  double t_shadow_s_;
};

TEST(StringThermal, CoolingCurveAfterEnteringShadow) {
  StringRigParams p = small_rig_params();
  p.thermal_model = true;
  p.thermal_dt = 5.0;
  StringRig rig(p, nullptr, std::make_shared<ForcedShadow>(100.0));
  const double t0 = broadside_equilibrium(p.thermal_alpha, p.thermal_epsilon, 1.0);
  // The update whose interval has its middle after 100 s is the first dark one: find the time
  // the temperatures refer to just before it.
  // Updates fall on the first step end at least thermal_dt after the previous one (~0.24 s late
  // here), so the update just after 100 s still covers a lit interval.
  rig.advance_to(100.6);
  const double t_start = rig.state().last_thermal_s;
  EXPECT_GE(t_start, 100.0);
  EXPECT_LT(t_start, 100.6);
  EXPECT_NEAR(rig.string_temperature_stats(0).mean_K / t0, 1.0, 1e-9);
  // Radiative cooling in the dark: T = (T0^-3 + 3 k t)^(-1/3), k = 2 eps sigma / (rho r_w c).
  const double k = 2.0 * p.thermal_epsilon * kSigma / (p.rhow * p.rw * p.wire_heat_capacity);
  for (double t_end : {130.0, 300.0, 700.0}) {
    rig.advance_to(t_end);
    const double dt = rig.state().last_thermal_s - t_start;
    const double t_ref = 1.0 / std::cbrt(1.0 / (t0 * t0 * t0) + 3.0 * k * dt);
    for (int s = 0; s < rig.string_count(); ++s) {
      const TemperatureStats st = rig.string_temperature_stats(s);
      EXPECT_NEAR(st.mean_K / t_ref, 1.0, 1e-9) << "t = " << t_end;
      EXPECT_NEAR(st.max_K / st.min_K, 1.0, 1e-12);
    }
  }
  EXPECT_LT(rig.string_temperature_stats(0).mean_K, 0.55 * t0);  // lags, but cools a lot
}

TEST(StringThermal, EclipseContractsTheRigAndRaisesTheTension) {
  StringRigParams p;  // 20 km tethers, 2 of them
  p.Nw = 2;
  p.Np = 20;
  p.t_forced_spinup = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;
  p.material_damping = 0.05;  // damp the longitudinal ringing of the sudden contraction
  p.thermal_dt = 5.0;
  const double t_dark = 500.0;
  StringRig rig(p, nullptr, std::make_shared<ForcedShadow>(t_dark));
  // Averages over the last 100 s before a time.
  auto averages = [&](double t_end, double* radius, double* tension) {
    *radius = *tension = 0.0;
    const int n = 100;
    for (int i = 1; i <= n; ++i) {
      rig.advance_to(t_end - 100.0 + i);
      *radius += (rig.point_position(1) - rig.point_position(0)).norm() / n;
      *tension += rig.get_tension(0) / n;
    }
  };
  double r_lit, tension_lit, r_dark, tension_dark;
  averages(t_dark, &r_lit, &tension_lit);
  averages(t_dark + 900.0, &r_dark, &tension_dark);
  const double dT = rig.string_temperature_stats(0).mean_K -
                    broadside_equilibrium(p.thermal_alpha, p.thermal_epsilon, 1.0);
  EXPECT_LT(dT, -150.0);
  // Contraction: the rest length shrinks by alpha dT (the temperature keeps falling during the
  // averaging window, so compare with the window's mean temperature change loosely).
  const double expected = p.thermal_expansion * dT * r_lit;
  EXPECT_LT(r_dark - r_lit, 0.0);
  EXPECT_NEAR((r_dark - r_lit) / expected, 1.0, 0.1)
      << r_dark - r_lit << " m vs " << expected << " m";
  // Angular momentum is conserved, so the shorter rig spins faster: T ~ Omega^2 r ~ r^-3.
  EXPECT_GT(tension_dark / tension_lit - 1.0, 0.5 * 3.0 * (r_lit - r_dark) / r_lit);
}

// ---------------------------------------------------------------------------- Coulomb

TEST(StringCoulomb, RepulsionPushesOutwardWithTheLineChargeMagnitude) {
  StringRigParams p = small_rig_params();
  p.Nw = 4;
  p.coulomb_repulsion = true;
  p.coulomb_shielding_radius = 200.0;  // r0 [m]
  p.material_damping = 0.05;
  StringRig rig(p);
  // Tether 0 along +y; the other three roots meet it at the hub (distance = node radius).
  const double V = p.tether_voltage, a = p.rwstar, r0 = 200.0, eps0 = 8.8541878128e-12;
  const double q = 4.0 * kPi * eps0 * V / std::log(1.0 + (r0 / a) * (r0 / a));  // [C/m]
  for (int k = 1; k < p.Np; ++k) {
    const Vec3 r = rig.node_position(0, k) - rig.point_position(0);
    const double d = r.norm();
    const double d2 = d * d + a * a;
    const double field = q / (2.0 * kPi * eps0) * r0 * r0 * d / (d2 * (d2 + r0 * r0));
    const Vec3 f = rig.coulomb_force_per_length(0, k);
    EXPECT_GT(f.dot(r), 0.0) << "repulsive: away from the hub";
    EXPECT_NEAR(f.norm() / (3.0 * q * field), 1.0, 1e-9) << "node " << k;
  }
  // Order of magnitude at the first node (222 m): comparable to the E-sail force (~0.5 uN/m).
  const double f1 = rig.coulomb_force_per_length(0, 1).norm();
  EXPECT_GT(f1, 1e-7);
  EXPECT_LT(f1, 1e-5);
  // In the running rig the outward push raises the root tension by about its integral.
  StringRigParams p_off = p;
  p_off.coulomb_repulsion = false;
  StringRig rig_off(p_off);
  double push = 0.0;
  const double ds = p.L0init / (p.Np - 1);
  for (int k = 1; k < p.Np; ++k) {
    const Vec3 r = (rig.node_position(0, k) - rig.point_position(0)).normalized();
    push += (k == p.Np - 1 ? 0.5 : 1.0) * ds * rig.coulomb_force_per_length(0, k).dot(r);
  }
  double dT = 0.0;
  const int n = 200;
  for (int i = 1; i <= n; ++i) {
    rig.advance_to(i * 1.0);
    rig_off.advance_to(i * 1.0);
    if (i > 100) dT += (rig.get_tension(0) - rig_off.get_tension(0)) / (n - 100);
  }
  EXPECT_NEAR(dT / push, 1.0, 0.1) << dT << " N vs " << push << " N";
}

// ---------------------------------------------------------------------------- reels

TEST(StringReels, CapacityAndStoredLengthFromTheOptions) {
  StringRigParams p = small_rig_params();
  p.L0init = 2000.0;
  p.reel_stored_init = 500.0;  // 2.5 km of tether in all
  p.reel_capacity = 1500.0;    // full when 1.5 km is stored: outlet 1 km
  p.reel_min_leader = 100.0;
  p.reel_maxspeed = 5.0, p.reel_minspeed = -5.0, p.reel_maxacc = 1.0;
  p.auxtethers = true;
  StringRig rig(p);
  EXPECT_EQ(rig.get_tether_remaining_length(0), 500.0);
  const double f_aux = rig.string_info(rig.aux_string(0)).reel_speed_factor;
  EXPECT_NEAR(rig.get_auxtether_remaining_length(0), 500.0 * f_aux, 1e-9);
  // Reel out until empty: the outlet stops at 2.5 km.
  rig.set_reel_speed(0, 5.0, 0.0);
  rig.advance_to(150.0);
  EXPECT_EQ(rig.get_reel_status(0), static_cast<int>(ReelStatus::kEmpty));
  EXPECT_NEAR(rig.get_tether_outlet_length(0), 2500.0, 1e-9);
  EXPECT_NEAR(rig.get_tether_remaining_length(0), 0.0, 1e-9);
  // Reel in until full: the stored length reaches reel_capacity at outlet 1 km.
  rig.set_reel_speed(0, -5.0, 0.0);
  rig.advance_to(500.0);
  EXPECT_EQ(rig.get_reel_status(0), static_cast<int>(ReelStatus::kFull));
  EXPECT_NEAR(rig.get_tether_outlet_length(0), 1000.0, 1e-9);
  EXPECT_NEAR(rig.get_tether_remaining_length(0), 1500.0, 1e-9);
  // A reel larger than its tether stops at the leader length instead.
  StringRigParams q = p;
  q.auxtethers = false;
  q.reel_capacity = 1e5;
  q.reel_min_leader = 1500.0;
  StringRig rig2(q);
  rig2.set_reel_speed(0, -5.0, 0.0);
  rig2.advance_to(200.0);
  EXPECT_EQ(rig2.get_reel_status(0), static_cast<int>(ReelStatus::kFull));
  EXPECT_NEAR(rig2.get_tether_outlet_length(0), 1500.0, 1e-9);
  // Inconsistent options are refused with the option's name.
  StringRigParams bad = p;
  bad.reel_stored_init = 2000.0;
  try {
    StringRig r(bad);
    FAIL() << "accepted reel_stored_init > reel_capacity";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("reel_stored_init"), std::string::npos) << e.what();
  }
  bad = p;
  bad.reel_min_leader = 3000.0;
  EXPECT_THROW(StringRig r(bad), std::invalid_argument);
}

// ---------------------------------------------------------------------------- determinism

TEST(StringEnvironment, SameResultsForOneAndTwoThreads) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    StringRigParams p = electric_rig();
    p.Np = 20;
    p.thermal_model = true;
    p.coulomb_repulsion = true;
    p.auxtethers = true;
    p.omp_min_nodes = 0;  // OpenMP path even for this small rig
    StringRig rig(p, nullptr, std::make_shared<ForcedShadow>(30.0));
    double R = 3e7;
    rig.set_resistance(1, R);
    rig.advance_to(80.0);
    std::uint64_t h = test::state_hash(rig);
    h = test::hash_doubles(rig.state().temperature_K, h);
    h = test::hash_doubles(rig.state().potential_V, h);
    return h;
  };
  const std::uint64_t h1 = run(1), h2 = run(2);
  EXPECT_EQ(h1, h2);
}

}  // namespace
}  // namespace ves
