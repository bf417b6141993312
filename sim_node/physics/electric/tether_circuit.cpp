#include "physics/electric/tether_circuit.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "physics/electric/oml_current.hpp"

namespace ves {

namespace {

[[noreturn]] void fail(const std::string& what) {
  throw std::invalid_argument("solve_tether_circuit: " + what);
}

// The stream is built only on a failure: constructing one (its locale) per call cost more than
// the checks (solve_tether_circuit runs for every tether at every charge-balance iteration).
void validate(const TetherCircuitInput& in, const TetherElectricParams& p, double v_sc,
              const double* voltage_V) {
  if (in.n_points < 2) {
    std::ostringstream msg;
    msg << "n_points = " << in.n_points << " (a tether needs at least 2 points)";
    fail(msg.str());
  }
  if (in.segment_length_m == nullptr) fail("segment_length_m is null");
  if (voltage_V == nullptr) fail("voltage_V output buffer is null");
  for (int k = 0; k + 1 < in.n_points; ++k) {
    if (!(in.segment_length_m[k] > 0.0) || !std::isfinite(in.segment_length_m[k])) {
      std::ostringstream msg;
      msg << "segment_length_m[" << k << "] = " << in.segment_length_m[k]
          << " (must be finite and > 0)";
      fail(msg.str());
    }
  }
  if (in.density_m3 != nullptr) {
    for (int k = 0; k < in.n_points; ++k) {
      if (!(in.density_m3[k] >= 0.0) || !std::isfinite(in.density_m3[k])) {
        std::ostringstream msg;
        msg << "density_m3[" << k << "] = " << in.density_m3[k] << " (must be finite and >= 0)";
        fail(msg.str());
      }
    }
  } else if (!(in.uniform_density_m3 >= 0.0) || !std::isfinite(in.uniform_density_m3)) {
    std::ostringstream msg;
    msg << "uniform_density_m3 = " << in.uniform_density_m3 << " (must be finite and >= 0)";
    fail(msg.str());
  }
  if (!(in.potentiometer_Ohm >= 0.0) || !std::isfinite(in.potentiometer_Ohm)) {
    std::ostringstream msg;
    msg << "potentiometer_Ohm = " << in.potentiometer_Ohm << " (must be finite and >= 0)";
    fail(msg.str());
  }
  if (!(p.wire_radius_m > 0.0) || !std::isfinite(p.wire_radius_m)) {
    std::ostringstream msg;
    msg << "wire_radius_m = " << p.wire_radius_m << " (must be finite and > 0)";
    fail(msg.str());
  }
  if (!(p.resistivity_Ohm_m >= 0.0) || !std::isfinite(p.resistivity_Ohm_m)) {
    std::ostringstream msg;
    msg << "resistivity_Ohm_m = " << p.resistivity_Ohm_m << " (must be finite and >= 0)";
    fail(msg.str());
  }
  if (!(p.remote_unit_equivalent_length_m >= 0.0) ||
      !std::isfinite(p.remote_unit_equivalent_length_m)) {
    std::ostringstream msg;
    msg << "remote_unit_equivalent_length_m = " << p.remote_unit_equivalent_length_m
        << " (must be finite and >= 0)";
    fail(msg.str());
  }
  if (!std::isfinite(v_sc)) {
    std::ostringstream msg;
    msg << "spacecraft_potential_V = " << v_sc << " (must be finite)";
    fail(msg.str());
  }
}

// Maps root-first index k (0 = root) to the caller's array index.
struct IndexMap {
  int n;
  bool tip_first;
  int point(int k) const { return tip_first ? n - 1 - k : k; }
  // segment k joins root-first points k and k+1
  int segment(int k) const { return tip_first ? n - 2 - k : k; }
};

struct MarchResult {
  double residual_V;  // V_root + R_pot I_root - V_sc
  double d_residual;  // d residual / d V_tip
  double root_voltage_V;
  double root_current_A;
  double ru_current_A;
};

// Collection coefficient a_k [A/V^1/2] of root-first point k: C_k = a_k sqrt(V_k).
inline double point_coefficient(const TetherCircuitInput& in, const IndexMap& map, double oml_a1,
                                int k) {
  const int n = in.n_points;
  double w = 0.0;  // length owned by the point [m]
  if (k > 0) w += 0.5 * in.segment_length_m[map.segment(k - 1)];
  if (k < n - 1) w += 0.5 * in.segment_length_m[map.segment(k)];
  const double dens =
      in.density_m3 != nullptr ? in.density_m3[map.point(k)] : in.uniform_density_m3;
  return w * dens * oml_a1;  // oml_a1 = coefficient per unit density and length
}

// Collection C = a sqrt(V) and dC/dV for V > 0, zero otherwise.
inline void collect(double a, double v, double* c, double* dc) {
  if (v > 0.0) {
    const double sq = std::sqrt(v);
    *c = a * sq;
    *dc = 0.5 * a / sq;
  } else {
    *c = 0.0;
    *dc = 0.0;
  }
}

// Marches from the tip with V_tip = v_tip to the root. When store is true, writes voltages and
// segment currents into the caller's buffers.
MarchResult march(const TetherCircuitInput& in, const IndexMap& map, double r_per_m, double oml_a1,
                  double ru_a, double v_tip, double v_sc, bool store, double* voltage_V,
                  double* segment_current_A) {
  const int n = in.n_points;
  double v = v_tip, dv = 1.0;  // potential of the current point and its derivative wrt V_tip
  double c, dc;
  collect(ru_a, v, &c, &dc);
  const double ru_current = c;
  double cur = c, dcur = dc * dv;  // current entering the segment on the root side
  collect(point_coefficient(in, map, oml_a1, n - 1), v, &c, &dc);
  cur += c;
  dcur += dc * dv;
  if (store) voltage_V[map.point(n - 1)] = v;
  for (int k = n - 2; k >= 0; --k) {
    const double r_seg = r_per_m * in.segment_length_m[map.segment(k)];  // [Ohm]
    if (store && segment_current_A != nullptr) segment_current_A[map.segment(k)] = cur;
    v += r_seg * cur;  // going rootward the potential rises by the ohmic drop
    dv += r_seg * dcur;
    collect(point_coefficient(in, map, oml_a1, k), v, &c, &dc);
    cur += c;
    dcur += dc * dv;
    if (store) voltage_V[map.point(k)] = v;
  }
  MarchResult r;
  r.root_voltage_V = v;
  r.root_current_A = cur;
  r.ru_current_A = ru_current;
  r.residual_V = v + in.potentiometer_Ohm * cur - v_sc;
  r.d_residual = dv + in.potentiometer_Ohm * dcur;
  return r;
}

}  // namespace

double tether_resistance_per_length_Ohm_per_m(const TetherElectricParams& params) {
  return wire_resistance_per_length_Ohm_per_m(params.resistivity_Ohm_m, params.wire_radius_m);
}

TetherCircuitResult solve_tether_circuit(const TetherCircuitInput& input,
                                         const TetherElectricParams& params,
                                         double spacecraft_potential_V, double* voltage_V,
                                         double* segment_current_A) {
  validate(input, params, spacecraft_potential_V, voltage_V);
  const IndexMap map{input.n_points, input.order == TetherOrder::kTipFirst};
  TetherCircuitResult result;
  const double v_sc = spacecraft_potential_V;

  if (!(v_sc > 0.0)) {  // no electron collection anywhere
    for (int k = 0; k < input.n_points; ++k) voltage_V[k] = v_sc;
    if (segment_current_A != nullptr)
      for (int k = 0; k + 1 < input.n_points; ++k) segment_current_A[k] = 0.0;
    result.root_voltage_V = result.tip_voltage_V = v_sc;
    return result;
  }

  const double r_per_m = tether_resistance_per_length_Ohm_per_m(params);
  const double oml_a1 = oml_coefficient_A_per_m_sqrtV(1.0, params.wire_radius_m);
  const double ru_density = input.density_m3 != nullptr
                                ? input.density_m3[map.point(input.n_points - 1)]
                                : input.uniform_density_m3;
  const double ru_a = oml_a1 * ru_density * params.remote_unit_equivalent_length_m;

  // Residual F(V_tip) is strictly increasing; F(0) = -V_sc < 0 and F(V_sc) >= 0.
  double lo = 0.0, hi = v_sc;
  double v_tip = v_sc;  // Newton from the no-drop end
  const double tol_V = 1e-14 * v_sc;
  int it = 0;
  for (; it < 200; ++it) {
    const MarchResult m =
        march(input, map, r_per_m, oml_a1, ru_a, v_tip, v_sc, false, nullptr, nullptr);
    if (m.residual_V == 0.0) break;
    if (m.residual_V > 0.0) {
      hi = v_tip;
    } else {
      lo = v_tip;
    }
    double next = v_tip - m.residual_V / m.d_residual;
    if (!(m.d_residual > 0.0) || !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::fabs(next - v_tip);
    v_tip = next;
    if (step <= tol_V || hi - lo <= tol_V) break;
  }
  const MarchResult m =
      march(input, map, r_per_m, oml_a1, ru_a, v_tip, v_sc, true, voltage_V, segment_current_A);
  result.root_current_A = m.root_current_A;
  result.root_voltage_V = m.root_voltage_V;
  result.tip_voltage_V = v_tip;
  result.potentiometer_drop_V = input.potentiometer_Ohm * m.root_current_A;
  result.remote_unit_current_A = m.ru_current_A;
  result.iterations = it + 1;
  return result;
}

}  // namespace ves
