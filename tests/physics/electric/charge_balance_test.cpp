// Spacecraft potential from the gun / tether current balance (charge_balance.hpp), and the thrust
// of a rig computed with each point's own potential (tether_thrust.hpp).
#include "physics/electric/charge_balance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/electric/esail_force.hpp"
#include "physics/electric/oml_current.hpp"
#include "physics/electric/tether_thrust.hpp"

namespace ves {
namespace {

constexpr double kDensity = 7.3e6;
constexpr double kLength = 20e3;
constexpr int kNp = 30;

// A flat rig of nw straight radial tethers in the y-z plane (facing a wind along +x).
struct Rig {
  int nw;
  std::vector<std::vector<double>> seg, volt, cur;
  std::vector<std::vector<Vec3>> pos;
  std::vector<TetherCircuitInput> in;
  std::vector<double*> vptr, cptr;
  std::vector<TetherCircuitResult> res;
  explicit Rig(int n_tethers, double r_pot = 0.0) : nw(n_tethers) {
    seg.assign(nw, std::vector<double>(kNp - 1, kLength / (kNp - 1)));
    volt.assign(nw, std::vector<double>(kNp));
    cur.assign(nw, std::vector<double>(kNp - 1));
    pos.assign(nw, std::vector<Vec3>(kNp));
    in.resize(nw);
    res.resize(nw);
    for (int w = 0; w < nw; ++w) {
      const double phi = 2.0 * constants::kPi * w / nw;
      for (int k = 0; k < kNp; ++k)
        pos[w][k] = (kLength * k / (kNp - 1)) * Vec3(0.0, std::cos(phi), std::sin(phi));
      in[w].n_points = kNp;
      in[w].segment_length_m = seg[w].data();
      in[w].uniform_density_m3 = kDensity;
      in[w].potentiometer_Ohm = r_pot;
      vptr.push_back(volt[w].data());
      cptr.push_back(cur[w].data());
    }
  }
  ChargeBalanceResult balance(const GunCommand& gun, const TetherElectricParams& p = {}) {
    return solve_charge_balance(in.data(), nw, p, ElectronGunLimits{}, gun, vptr.data(),
                                cptr.data(), res.data());
  }
  Vec3 thrust(const Vec3& wind) const {
    Vec3 f = Vec3::Zero();
    for (int w = 0; w < nw; ++w)
      f += tether_esail_force_N(kNp, pos[w].data(), seg[w].data(), volt[w].data(), wind, kDensity,
                                nullptr);
    return f;
  }
};

TEST(ChargeBalance, GunCurrentBelowCollectionCapacity) {
  Rig rig(70);
  const GunCommand gun{2e-3, 20e3};  // 40 W; the rig could collect ~5 mA at 20 kV
  const ChargeBalanceResult r = rig.balance(gun);
  EXPECT_LE(r.spacecraft_potential_V, gun.voltage_V);
  EXPECT_NEAR(r.collected_current_A / r.escaping_gun_current_A, 1.0, 1e-9);
  EXPECT_EQ(r.returning_gun_current_A, 0.0);  // V_sc far below V_gun - dE: all escapes
  // Small ohmic drop: I = 70 L a sqrt(V_sc) gives V_sc = (I / (70 L a))^2 within 0.2 %.
  const double a = oml_coefficient_A_per_m_sqrtV(kDensity, 1.8e-5);
  const double v_expected = std::pow(gun.current_A / (70 * kLength * a), 2);
  EXPECT_NEAR(r.spacecraft_potential_V / v_expected, 1.0, 2e-3);
  double sum = 0.0;
  for (const TetherCircuitResult& t : rig.res) sum += t.root_current_A;
  EXPECT_NEAR(sum, r.collected_current_A, 1e-18);
  EXPECT_LT(r.evaluations, 60);
}

TEST(ChargeBalance, GunCurrentAboveCollectionCapacityPartlyReturns) {
  Rig rig(70);
  const GunCommand gun{0.02, 20e3};  // 400 W
  const ChargeBalanceResult r = rig.balance(gun);
  const double de = gun_energy_width_eV(ElectronGunLimits{}, gun.voltage_V);
  EXPECT_LE(r.spacecraft_potential_V, gun.voltage_V);
  EXPECT_GT(r.spacecraft_potential_V, gun.voltage_V - de);
  EXPECT_GT(r.returning_gun_current_A, 0.0);
  EXPECT_NEAR(r.collected_current_A / r.escaping_gun_current_A, 1.0, 1e-9);
  EXPECT_NEAR(r.escaping_gun_current_A + r.returning_gun_current_A, gun.current_A, 1e-15);
}

TEST(ChargeBalance, NoGunNoCharge) {
  Rig rig(4);
  const ChargeBalanceResult r = rig.balance(GunCommand{0.0, 20e3});
  EXPECT_EQ(r.spacecraft_potential_V, 0.0);
  EXPECT_EQ(r.collected_current_A, 0.0);
}

TEST(ChargeBalance, ThrustFallsWithPotentiometerDrop) {
  const Vec3 wind(400e3, 0.0, 0.0);
  double prev_thrust = 1e30;
  for (double r_pot : {0.0, 1e6, 1e7, 3e7, 1e8}) {
    Rig rig(8, r_pot);
    const GunCommand gun{0.02, 20e3};  // beam exceeds collection: V_sc near V_gun
    const ChargeBalanceResult r = rig.balance(gun);
    const Vec3 f = rig.thrust(wind);
    EXPECT_GT(f.x(), 0.0);
    EXPECT_NEAR(f.y(), 0.0, 1e-9 * f.x());
    EXPECT_LT(f.x(), prev_thrust) << r_pot;
    if (r_pot == 0.0) {
      // Uniform-potential estimate: 8 L 0.18 (V - V1) sqrt(eps0 m_p n) v, within the ohmic drop.
      const double per_length =
          esail_thrust_per_length_N_per_m(r.spacecraft_potential_V, kDensity, 400e3, 400e3);
      EXPECT_NEAR(f.x() / (8 * kLength * per_length), 1.0, 2e-3);
    }
    prev_thrust = f.x();
  }
}

TEST(ChargeBalance, DeterministicBitwise) {
  Rig a(12, 1e6), b(12, 1e6);
  const GunCommand gun{3e-3, 15e3};
  const ChargeBalanceResult ra = a.balance(gun), rb = b.balance(gun);
  EXPECT_EQ(ra.spacecraft_potential_V, rb.spacecraft_potential_V);
  EXPECT_EQ(a.volt, b.volt);
}

TEST(ChargeBalance, BadGunThrows) {
  Rig rig(2);
  EXPECT_THROW(rig.balance(GunCommand{-1.0, 1e3}), std::invalid_argument);
  EXPECT_THROW(rig.balance(GunCommand{1e-3, std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace ves
