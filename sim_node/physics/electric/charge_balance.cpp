#include "physics/electric/charge_balance.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ves {

namespace {

struct Evaluator {
  const TetherCircuitInput* tethers;
  int n;
  const TetherElectricParams& params;
  const ElectronGunLimits& limits;
  const GunCommand& gun;
  double* const* voltage_V;
  double* const* segment_current_A;
  TetherCircuitResult* results;
  int evaluations = 0;

  // Collected tether current at spacecraft potential v_sc [A]; fills the caller's buffers.
  double collected(double v_sc) {
    ++evaluations;
    double sum = 0.0;
    for (int i = 0; i < n; ++i) {
      double* seg = segment_current_A != nullptr ? segment_current_A[i] : nullptr;
      const TetherCircuitResult r =
          solve_tether_circuit(tethers[i], params, v_sc, voltage_V[i], seg);
      if (results != nullptr) results[i] = r;
      sum += r.root_current_A;
    }
    return sum;
  }
  double escaping(double v_sc) const {
    return gun.current_A * gun_escape_fraction(limits, gun.voltage_V, v_sc);
  }
  double balance(double v_sc) { return collected(v_sc) - escaping(v_sc); }
};

}  // namespace

ChargeBalanceResult solve_charge_balance(const TetherCircuitInput* tethers, int n_tethers,
                                         const TetherElectricParams& params,
                                         const ElectronGunLimits& limits, const GunCommand& gun,
                                         double* const* voltage_V, double* const* segment_current_A,
                                         TetherCircuitResult* tether_results) {
  std::ostringstream msg;
  if (n_tethers < 0 || (n_tethers > 0 && (tethers == nullptr || voltage_V == nullptr))) {
    msg << "solve_charge_balance: n_tethers = " << n_tethers
        << " with null tether or voltage array";
    throw std::invalid_argument(msg.str());
  }
  for (int i = 0; i < n_tethers; ++i) {
    if (voltage_V[i] == nullptr) {
      msg << "solve_charge_balance: voltage_V[" << i << "] is null";
      throw std::invalid_argument(msg.str());
    }
  }
  validate_gun_limits(limits);
  if (!(gun.current_A >= 0.0) || !(gun.voltage_V >= 0.0) || !std::isfinite(gun.current_A) ||
      !std::isfinite(gun.voltage_V)) {
    msg << "solve_charge_balance: gun I = " << gun.current_A << " A, V = " << gun.voltage_V
        << " V (must be finite and >= 0; clamp with clamp_gun_command first)";
    throw std::invalid_argument(msg.str());
  }

  Evaluator ev{tethers,   n_tethers,         params,        limits, gun,
               voltage_V, segment_current_A, tether_results};
  ChargeBalanceResult out;
  double v_sc = 0.0;
  if (gun.current_A > 0.0 && gun.voltage_V > 0.0) {
    // G(0) = -I_gun f(0) < 0 (f(0) > 0 since V_gun > 0) and G(V_gun) = I_coll(V_gun) >= 0.
    double a = 0.0, fa = ev.balance(a);
    double b = gun.voltage_V, fb = ev.balance(b);
    if (fb <= 0.0) {
      v_sc = b;  // no tether collects (e.g. zero density): the beam stops escaping at V_gun
    } else {
      const double tol_V = 1e-12 * gun.voltage_V;
      int side = 0;  // Illinois: which end was kept last time
      for (int it = 0; it < 200 && b - a > tol_V; ++it) {
        double c = (a * fb - b * fa) / (fb - fa);
        // Safeguard: fall back to bisection if the secant point is not strictly inside.
        if (!(c > a && c < b)) c = 0.5 * (a + b);
        const double fc = ev.balance(c);
        if (fc == 0.0) {
          a = b = c;
          break;
        }
        if (fc < 0.0) {
          a = c;
          fa = fc;
          if (side == -1) fb *= 0.5;
          side = -1;
        } else {
          b = c;
          fb = fc;
          if (side == +1) fa *= 0.5;
          side = +1;
        }
      }
      v_sc = 0.5 * (a + b);
    }
  }
  // Final evaluation at the solution fills all output buffers consistently.
  out.collected_current_A = ev.collected(v_sc);
  out.spacecraft_potential_V = v_sc;
  out.escaping_gun_current_A = ev.escaping(v_sc);
  out.returning_gun_current_A = gun.current_A - out.escaping_gun_current_A;
  out.evaluations = ev.evaluations;
  return out;
}

}  // namespace ves
