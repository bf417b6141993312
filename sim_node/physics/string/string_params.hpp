// Parameters of the string engine (VESVISION-v2 tether rig). Field names are exactly the
// option names of the seed's Table 1: io::SimOptions derives from this struct, and the option
// registry (io/options.cpp) is the source of each option's default, unit, rule and help. The
// in-class defaults below repeat the registry's, because the physics core and its tests run
// without io/; tests/io/option_defaults_test.cpp fails when one differs. Fields marked "extra"
// are documented additions of this engine (docs/string_engine.md); only some are options.
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

struct StringRigParams {
  // --- rig geometry and discretisation ---
  int Nw = 70;           // number of main tethers
  int Np = 30;           // discretisation points per main tether (root and tip included)
  int Npaux = -1;        // points per auxiliary tether (-1: derived from Np and the length)
  double L0init = 20e3;  // initial main tether length [m]
  double CFL = 0.7;      // Courant number of the longitudinal wave over the shortest segment

  // --- main tether material (Hoytether: see hoytether_angle) ---
  double rw = 1.8e-5;                  // wire radius [m]
  double rhow = 2.7e3;                 // material density [kg/m^3]
  double Young = 7.2e10;               // Young modulus [Pa]
  double material_damping = 5e-4;      // fraction of critical damping of the grid-scale mode [-]
  double hoytether_angle = 30.0;       // angle of the secondary line to the primary line [deg]
  double thermal_expansion = 2.31e-5;  // linear thermal expansion coefficient [1/K]

  // --- masses ---
  double endmass = 0.3;                // Remote Unit mass at each tip [kg]
  double endmass1_factor = 1.0;        // factor on the endmass of tether 1 (numbering from 0)
  bool endmassmethod_explicit = true;  // true: point mass; false: tip enhancement of lambda
  double scmass = 1e3;                 // spacecraft (dry) mass [kg]
  double sc_radius = 1.0;              // spacecraft radius; tethers attach on its surface [m]

  // --- spin ---
  double spinperiod = 2500.0;      // target spin period [s]
  double t_forced_spinup = 480.0;  // duration of the smooth forced spin-up [s] (0: start spun)

  // --- auxiliary tethers (tip i to tip i+1) ---
  bool auxtethers = false;
  double auxmidmass = 0.0;                  // point mass at the middle of each auxtether [kg]
  double auxtether_lengthcoeff = 1.0;       // rest length / nominal arc length between tips
  bool circular_initial_auxtethers = true;  // initial shape: circular arc (else straight chord)
  bool exclude_auxtether1 = false;          // leave out auxtether number 1 (tip 1 to tip 2)
  double rwauxrel = 1.0, rhowauxrel = 1.0, Youngauxrel = 1.0;

  // --- extra tethers (radially outward from the Remote Units) ---
  bool extratethers = false;
  double extratether_rel_length = 0.5;  // length relative to the main tether
  double extraendmass = 0.15;           // point mass at each extratether tip [kg]
  bool exclude_extratether1 = false;
  double rwextrarel = 1.0, rhowextrarel = 1.0, Youngextrarel = 1.0;

  // --- reels ---
  double reel_minspeed = -0.1;  // min outlet speed (negative: reeling in) [m/s]
  double reel_maxspeed = 0.1;   // max outlet speed [m/s]
  double reel_maxacc = 0.1;     // max outlet acceleration [m/s^2]
  // Reel capacity (options reel_capacity, reel_stored_init; aux/extra reels scale both by their
  // initial length over L0init). A reel holds outlet + stored = L0init + reel_stored_init of
  // tether; reeling out stops when nothing is stored (empty), reeling in stops when the stored
  // length reaches reel_capacity (full) or the outlet reaches the leader length, whichever first.
  double reel_capacity = 25e3;    // tether length a full main reel holds [m]
  double reel_stored_init = 5e3;  // tether length stored on each main reel at t = 0 [m]
  double reel_min_leader = 1e3;   // extra: shortest main outlet (leader) a reel keeps out [m]

  // --- constant solar wind (the app replaces it with a WindProvider) ---
  double nSW = 7.3e6;    // density at 1 au [1/m^3] (scaled as 1/r_AU^2)
  double vSW = 400e3;    // speed [m/s]
  double r_AU = 1.0;     // solar distance [au]
  double SWangle = 0.0;  // wind direction turned about +z [deg]

  // --- electrodynamics (docs/string_engine.md "Environment coupling", docs/electric_model.md) ---
  // electric_model = true: every main tether's current-voltage profile is the 1-D BVP
  // (tether_circuit) on its own grid, the spacecraft potential closes the charge balance with the
  // electron gun (charge_balance), and the E-sail force uses each point's own potential.
  // electric_model = false: every main tether sits at tether_voltage (mechanical studies).
  bool electric_model = true;    // extra
  double electric_dt = 10.0;     // extra: sim time between circuit solves [s] (> 0)
  double tether_voltage = 20e3;  // extra: initial gun voltage (fixed potential if no model) [V]
  double resistivity = 2.65e-8;  // wire resistivity [Ohm m] (aluminium at 20 C)
  double max_resistance = 1e9;   // potentiometer range 0..max_resistance [Ohm]
  double gun_maxcurrent = 0.05;  // [A]
  double gun_maxvoltage = 4e4;   // [V]
  double gun_perveance = 6e-7;   // I <= K V^(3/2) [A/V^1.5]
  double gun_maxpower = 400.0;   // [W]
  double gun_rel_energywidth = 0.02;  // beam dE/E
  double gun_min_energywidth = 50.0;  // beam dE floor [eV]
  // extra: initial gun current [A]; < 0: the largest allowed at tether_voltage.
  double gun_initial_current = -1.0;

  // --- thermal model (docs/thermal_model.md) ---
  bool thermal_model = true;          // extra: per-point wire temperature drives the rest length
  double thermal_dt = 5.0;            // extra: sim time between temperature updates [s] (> 0)
  double thermal_alpha = 0.1;         // optical absorptivity
  double thermal_epsilon = 0.03;      // infrared emissivity
  double wire_heat_capacity = 897.0;  // specific heat [J/(kg K)] (aluminium)
  double solar_constant = 1361.0;     // extra: irradiance at 1 au [W/m^2]
  double thermal_T_ref = 293.15;      // extra: temperature at which the rest length is nominal [K]

  // --- Coulomb repulsion between main tethers (coulomb_repulsion.hpp) ---
  bool coulomb_repulsion = false;
  double rwstar = 1e-3;                   // effective electric radius [m]
  double coulomb_dt = 1.0;                // extra: sim time between force updates [s]
  int coulomb_neighbours = 3;             // extra: tethers on each side that interact
  double coulomb_shielding_radius = 0.0;  // extra: r0 [m]; <= 0: 2 lambda_De of the wind
  double electron_temperature_eV = 12.0;  // extra: solar wind T_e for lambda_De [eV]

  // --- spacecraft rigid body (attitude computed without back-reaction) ---
  // extra: inertia tensor about the centre of mass, body frame [kg m^2] (option sc_inertia);
  // zero: a uniform sphere, 2/5 scmass sc_radius^2 on every axis.
  Mat3 sc_inertia = Mat3::Zero();

  // --- execution ---
  // extra: use OpenMP threads only for rigs with at least this many points. 8192 keeps the
  // default rig (2100 points) serial, the fastest measured on the shared 2-core machine.
  long omp_min_nodes = 8192;
};

// Throws std::invalid_argument naming the option, its value and the reason when a value is
// impossible (negative mass, Np < 2, CFL outside (0,1), ...).
void validate_string_rig_params(const StringRigParams& p);

// Effective line properties of a Hoytether made of one primary line and one secondary line at
// angle theta to it (same wire): lambda = rho pi rw^2 (1 + 1/cos theta); axial stiffness
// EA = E pi rw^2 (1 + cos^3 theta). See docs/string_engine.md.
struct LineProperties {
  double lambda_kg_per_m = 0.0;  // line density
  double EA_N = 0.0;             // axial stiffness
  double wave_speed_m_per_s() const;
};
LineProperties hoytether_line(double rw_m, double rho_kg_m3, double young_Pa, double angle_deg);

}  // namespace ves
