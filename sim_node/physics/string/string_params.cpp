#include "physics/string/string_params.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/common/inertia_tensor.hpp"

namespace ves {

namespace {

[[noreturn]] void fail(const char* name, double value, const char* reason) {
  std::ostringstream os;
  os << "StringRigParams: option " << name << " = " << value << " is invalid: " << reason;
  throw std::invalid_argument(os.str());
}

void require_finite(const char* name, double v) {
  if (!std::isfinite(v)) fail(name, v, "must be a finite number");
}
void require_positive(const char* name, double v) {
  require_finite(name, v);
  if (!(v > 0.0)) fail(name, v, "must be > 0");
}
void require_nonnegative(const char* name, double v) {
  require_finite(name, v);
  if (v < 0.0) fail(name, v, "must be >= 0");
}

}  // namespace

void validate_string_rig_params(const StringRigParams& p) {
  if (p.Nw < 1) fail("Nw", p.Nw, "need at least one tether");
  if (p.Np < 2) fail("Np", p.Np, "need at least 2 points per tether");
  if (p.Npaux != -1 && p.Npaux < 3)
    fail("Npaux", p.Npaux, "need at least 3 points per auxtether (or -1 for derived)");
  require_positive("L0init", p.L0init);
  require_finite("CFL", p.CFL);
  if (!(p.CFL > 0.0 && p.CFL < 1.0)) fail("CFL", p.CFL, "must be in (0, 1) for stability");
  require_positive("rw", p.rw);
  require_positive("rhow", p.rhow);
  require_positive("Young", p.Young);
  require_nonnegative("material_damping", p.material_damping);
  if (p.material_damping >= 0.5)
    fail("material_damping", p.material_damping, "must be < 0.5 (explicit scheme stability)");
  require_finite("hoytether_angle", p.hoytether_angle);
  if (p.hoytether_angle < 0.0 || p.hoytether_angle >= 85.0)
    fail("hoytether_angle", p.hoytether_angle, "must be in [0, 85) degrees");
  require_finite("thermal_expansion", p.thermal_expansion);  // negative for e.g. aramid
  require_nonnegative("endmass", p.endmass);
  require_nonnegative("endmass1_factor", p.endmass1_factor);
  require_positive("scmass", p.scmass);
  require_positive("sc_radius", p.sc_radius);
  require_positive("spinperiod", p.spinperiod);
  require_nonnegative("t_forced_spinup", p.t_forced_spinup);
  require_nonnegative("auxmidmass", p.auxmidmass);
  require_positive("auxtether_lengthcoeff", p.auxtether_lengthcoeff);
  require_positive("rwauxrel", p.rwauxrel);
  require_positive("rhowauxrel", p.rhowauxrel);
  require_positive("Youngauxrel", p.Youngauxrel);
  require_positive("extratether_rel_length", p.extratether_rel_length);
  require_nonnegative("extraendmass", p.extraendmass);
  require_positive("rwextrarel", p.rwextrarel);
  require_positive("rhowextrarel", p.rhowextrarel);
  require_positive("Youngextrarel", p.Youngextrarel);
  require_finite("reel_minspeed", p.reel_minspeed);
  require_finite("reel_maxspeed", p.reel_maxspeed);
  if (p.reel_minspeed > 0.0) fail("reel_minspeed", p.reel_minspeed, "must be <= 0");
  if (p.reel_maxspeed < 0.0) fail("reel_maxspeed", p.reel_maxspeed, "must be >= 0");
  require_positive("reel_maxacc", p.reel_maxacc);
  require_positive("reel_capacity", p.reel_capacity);
  require_nonnegative("reel_stored_init", p.reel_stored_init);
  if (p.reel_stored_init > p.reel_capacity)
    fail("reel_stored_init", p.reel_stored_init, "must be <= reel_capacity (the reel overflows)");
  require_positive("reel_min_leader", p.reel_min_leader);
  if (p.reel_min_leader > p.L0init)
    fail("reel_min_leader", p.reel_min_leader, "must be <= L0init (the initial outlet)");
  require_positive("electric_dt", p.electric_dt);
  require_nonnegative("tether_voltage", p.tether_voltage);
  require_nonnegative("resistivity", p.resistivity);
  require_nonnegative("max_resistance", p.max_resistance);
  require_nonnegative("gun_maxcurrent", p.gun_maxcurrent);
  require_nonnegative("gun_maxvoltage", p.gun_maxvoltage);
  require_nonnegative("gun_perveance", p.gun_perveance);
  require_nonnegative("gun_maxpower", p.gun_maxpower);
  require_nonnegative("gun_rel_energywidth", p.gun_rel_energywidth);
  require_nonnegative("gun_min_energywidth", p.gun_min_energywidth);
  require_finite("gun_initial_current", p.gun_initial_current);
  require_positive("thermal_dt", p.thermal_dt);
  require_finite("thermal_alpha", p.thermal_alpha);
  if (p.thermal_alpha < 0.0 || p.thermal_alpha > 1.0)
    fail("thermal_alpha", p.thermal_alpha, "must be in [0, 1]");
  require_finite("thermal_epsilon", p.thermal_epsilon);
  if (!(p.thermal_epsilon > 0.0) || p.thermal_epsilon > 1.0)
    fail("thermal_epsilon", p.thermal_epsilon, "must be in (0, 1]");
  require_positive("wire_heat_capacity", p.wire_heat_capacity);
  require_nonnegative("solar_constant", p.solar_constant);
  require_positive("thermal_T_ref", p.thermal_T_ref);
  require_positive("rwstar", p.rwstar);
  require_positive("coulomb_dt", p.coulomb_dt);
  if (p.coulomb_neighbours < 1) fail("coulomb_neighbours", p.coulomb_neighbours, "must be >= 1");
  require_finite("coulomb_shielding_radius", p.coulomb_shielding_radius);
  require_positive("electron_temperature_eV", p.electron_temperature_eV);
  require_nonnegative("nSW", p.nSW);
  require_nonnegative("vSW", p.vSW);
  require_positive("r_AU", p.r_AU);
  require_finite("SWangle", p.SWangle);
  require_finite("tether_voltage", p.tether_voltage);
  require_positive("thermal_T_ref", p.thermal_T_ref);
  if (p.omp_min_nodes < 0) fail("omp_min_nodes", double(p.omp_min_nodes), "must be >= 0");
  // sc_inertia: zero (the default sphere) or a physical tensor.
  if (!p.sc_inertia.isZero()) {
    const std::string problem = inertia_tensor_problem(p.sc_inertia);
    if (!problem.empty())
      throw std::invalid_argument("StringRigParams: option sc_inertia is invalid: " + problem);
  }
}

double LineProperties::wave_speed_m_per_s() const {
  return std::sqrt(EA_N / lambda_kg_per_m);
}

LineProperties hoytether_line(double rw_m, double rho_kg_m3, double young_Pa, double angle_deg) {
  // One primary line along the tether plus one secondary line at angle theta, bonded at the
  // junctions (Forward & Hoyt, "Space tethers", Sci. Am. 1999 geometry): per unit tether length
  // the secondary line has length 1/cos(theta) (mass) and, stretched by eps cos^2(theta) under
  // an axial strain eps, adds an axial force E A eps cos^3(theta) (stiffness).
  const double theta = angle_deg * 3.14159265358979323846 / 180.0;
  const double c = std::cos(theta);
  const double area_m2 = 3.14159265358979323846 * rw_m * rw_m;
  LineProperties lp;
  lp.lambda_kg_per_m = rho_kg_m3 * area_m2 * (1.0 + 1.0 / c);
  lp.EA_N = young_Pa * area_m2 * (1.0 + c * c * c);
  return lp;
}

}  // namespace ves
