// Temperature of a thin tether wire in sunlight and shadow, and its thermal expansion.
//
// Heat balance per unit length of a round wire of radius r_w (docs/thermal_model.md):
//   absorbed  P_a = alpha S r_AU^-2 f_ill (2 r_w) |sin psi|    (psi: angle wire - sunlight,
//                                                               f_ill: illuminated fraction)
//   emitted   P_e = eps sigma (T^4 - T_bg^4) (2 pi r_w)
//   capacity  C'  = rho_w pi r_w^2 c
//   dT/dt = (P_a - P_e) / C' = k (T_eq^4 - T^4),  k = 2 eps sigma / (rho_w r_w c).
// The equilibrium of a wire perpendicular to the sunlight is T = (alpha S / (pi eps sigma))^1/4
// (+ T_bg^4 inside), 295.65 K for alpha = eps at 1 au.
//
// Time stepping: the EXACT solution over the step with the illumination held constant. With
// u = T / T_eq and tau = k T_eq^3 t the ODE separates:
//   Psi(u1) = Psi(u0) + tau,  Psi(u) = (ln|(1+u)/(1-u)| + 2 atan u) / 4,
// solved by bracketed Newton (2-4 iterations for engine-sized steps); in full shadow
// (T_eq = 0) T1 = (T0^-3 + 3 k t)^(-1/3). Any step size is stable: the result lies between T0 and
// T_eq, and one long step equals many short ones. The only error is holding the illumination and
// the wire direction constant over the step (first order in their change).
//
// Thermal expansion: the rest length follows L = L_ref (1 + alpha_th (T - T_ref)).
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

namespace constants {
constexpr double kStefanBoltzmann_W_m2K4 =
    5.670374419e-8;                             // sigma (CODATA 2018, exact) [W/m^2/K^4]
constexpr double kSolarConstant_W_m2 = 1361.0;  // total solar irradiance at 1 au [W/m^2]
}  // namespace constants

struct WireThermalParams {
  double absorptivity = 0.1;              // thermal_alpha (one minus albedo)
  double emissivity = 0.03;               // thermal_epsilon (infrared)
  double wire_radius_m = 1.8e-5;          // rw [m]
  double density_kg_m3 = 2.7e3;           // rhow [kg/m^3]
  double specific_heat_J_kgK = 897.0;     // aluminium at 25 C (CRC Handbook) [J/(kg K)]
  double solar_constant_W_m2 = 1361.0;    // S at 1 au [W/m^2]
  double r_AU = 1.0;                      // solar distance [au]
  double background_temperature_K = 0.0;  // radiative sink temperature [K]
};

// Throws std::invalid_argument naming the bad field.
void validate_wire_thermal_params(const WireThermalParams& params);

// |sin| of the angle between unit wire direction and the unit sun direction, i.e. |e x s|.
double wire_sun_sine(const Vec3& wire_unit, const Vec3& sun_unit);

// Absorbed solar power per length [W/m] for |sin psi| = sun_sine and illuminated fraction
// illuminated_fraction in [0, 1].
double wire_absorbed_power_W_per_m(const WireThermalParams& params, double sun_sine,
                                   double illuminated_fraction);

// Net infrared emission per length [W/m] at temperature T [K].
double wire_emitted_power_W_per_m(const WireThermalParams& params, double temperature_K);

// Heat capacity per length rho pi r^2 c [J/(m K)].
double wire_heat_capacity_J_per_mK(const WireThermalParams& params);

// Radiative cooling coefficient k of dT/dt = k (T_eq^4 - T^4) [1/(K^3 s)].
double wire_cooling_coefficient(const WireThermalParams& params);

// Equilibrium temperature [K] for the given illumination.
double wire_equilibrium_temperature_K(const WireThermalParams& params, double sun_sine,
                                      double illuminated_fraction);

// dT/dt [K/s].
double wire_temperature_rate_K_per_s(const WireThermalParams& params, double temperature_K,
                                     double sun_sine, double illuminated_fraction);

// Temperature after a step dt_s >= 0 [s] with illumination held constant over the step.
double advance_wire_temperature_K(const WireThermalParams& params, double temperature_K,
                                  double sun_sine, double illuminated_fraction, double dt_s);

// Advances all point temperatures of one tether in place. positions_m gives the wire direction
// (central differences), sun_unit the unit vector toward the Sun (-x in the Sun-spacecraft
// frame), illuminated_fraction per point (nullptr: fully lit). No allocation.
void advance_tether_temperatures(const WireThermalParams& params, int n_points,
                                 const Vec3* positions_m, const Vec3& sun_unit,
                                 const double* illuminated_fraction, double dt_s,
                                 double* temperature_K);

// Rest length [m] at temperature T of a piece with length reference_length_m at T_ref.
double thermal_rest_length_m(double reference_length_m, double temperature_K,
                             double reference_temperature_K, double expansion_per_K);

}  // namespace ves
