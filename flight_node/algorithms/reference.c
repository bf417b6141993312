/*
 * reference.c -- the reference E-sail flight algorithm: every flight mode of seed Table 2,
 * flown only through the Table 2 C API and only with what the sensors tell it.
 * docs/flight_algorithms.md gives the equations with their derivation and the measured results.
 *
 * Modes (the user's requests, switched at any time by keys or event scripts):
 *   - hold (turning mode 0): the spin axis is held at the attitude it had when the last turn
 *     ended (or when the gun came up);
 *   - turning +-1, +-2: the spin axis n turns about a fixed axis of the Sun-spacecraft frame:
 *     +1 about +z (n from +x toward +y), -1 about -z (toward -y), +2 about -y (n from +x toward
 *     +z), -2 about +y (toward -z). With the parameter sail_angle_deg the turn stops by itself
 *     once the sail angle (between n and the measured wind) reaches it, and the attitude is held;
 *   - inclined thrust maximisation: on-off modulation, full voltage only over the two thrusting
 *     arcs where the tether lies closest to the wind's projection on the spin plane;
 *   - potential damping: tether oscillations damped by the tether voltages, only when requested.
 * Always: the spin rate held by the Remote Unit thrusters; the gun ramped up once the rig spins.
 *
 * Attitude by voltage modulation synchronous with the rotation (P. Toivanen, P. Janhunen, "Spin
 * plane control and thrust vectoring of electric solar wind sail", J. Propulsion and Power 29,
 * 2013). The E-sail force per length on a tether along t in a wind v is dF/ds = k V v_perp with
 * v_perp = v - (v.t) t (Janhunen and Sandroos 2007), so a tether of length L at voltage V exerts
 * on the sail the torque  tau = k V L^2/2 (t x v)  (the (v.t)t part is along t and has no
 * moment). A uniform voltage gives no net torque over a revolution; the modulation
 *   V_w = V_0 (1 + a s_w),   s_w = (t_w x v^) . g / cos(alpha)
 * (alpha the sail angle, g a unit vector in the spin plane) gives the mean torque
 * a k V_0 L^2 v cos(alpha) / 4 per tether along g, which turns the angular momentum, and so the
 * spin axis, toward g: dn/dt = tau / |L_spin|. The hold mode closes a PI loop on the angle
 * between n and the held axis; the turning modes command g = a_turn x n at full amplitude.
 *
 * Inclined thrust (P. Toivanen, P. Janhunen, J. Envall, "Electric sail control mode for
 * amplified transverse thrust", arXiv:1411.4440): with a uniform voltage a flat sail at sail
 * angle alpha thrusts along v^ + cos(alpha) n, at alpha - atan(tan(alpha)/2) from the wind
 * (13.9 deg at alpha = 30 deg: about half the inclination). Applying the voltage only where
 * |t_w . e1| >= cos(RF_ARC_HALF_WIDTH_DEG) (e1 the unit projection of the wind on the spin
 * plane) keeps the tethers that give the most transverse force, and the thrust turns toward n:
 * its angle to the wind approaches alpha. The on-off pattern repeats every half revolution, so
 * it adds no torque of its own; the hold loop's modulation is added on top.
 *
 * Spin rate: each Remote Unit thruster pushes with F_w = -(m_eff / tau) L_w (omega_w -
 * omega_target) (the torque F_w L_w changes the tether's angular momentum m_eff L_w^2 omega_w
 * with the time constant tau). Voltage-based spin control needs the TI tether rig of P.
 * Janhunen, P. Toivanen, arXiv:1603.05563 (auxtethers galvanically joined to every other main
 * tether); vesvision's rigs have insulated auxtethers, so the thrusters do it here.
 *
 * Damping (only when requested): a tether moving downwind relative to the mean plane gets a
 * lower voltage, one moving upwind a higher one, so the wind does negative work on the
 * oscillation; the tip velocities are low-passed first (second order, corner RF_DAMP_FILTER
 * times the spin rate): the tip moves against the bulk of the tether in the first string mode,
 * and raw tip feedback pumps that mode (spin_control.c explains it in full).
 *
 * Sensors used: tip directions (camera), potentiometer drops, spacecraft potential, ion
 * detector (wind direction), reel outlet lengths, tether0_cut() and the user requests. A tether
 * whose tip the camera does not see, or whose reel reads 0 m (cut), is left out of every
 * estimate and gets no new command. With fewer than RF_MIN_TETHERS tethers seen, attitude
 * control stops and says so.
 *
 * State hook: the whole state is the one struct rf, saved and restored as bytes after a header.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "vesflight.h"

#define RF_MAX_TETHERS 256
#define RF_PI 3.14159265358979323846
#define RF_DEG (RF_PI / 180.0)
#define RF_GUN_VOLTAGE_V 20e3          /* [V] */
#define RF_GUN_CURRENT_A 0.02          /* [A] (20 kV x 20 mA = 400 W) */
#define RF_RAMP_S 2500.0               /* smoothstep of the gun voltage [s] */
#define RF_SETTLE_BLOCK_S 300.0        /* spin rate settled: two block means agree [s] */
#define RF_SETTLE_TOLERANCE 0.02       /* ... within this relative difference [-] */
#define RF_EFFECTIVE_TIP_MASS_KG 0.35  /* Remote Unit + a share of the tether [kg] */
#define RF_SPIN_TIME_CONSTANT_S 2000.0 /* tau of the spin-rate loop [s] */
#define RF_MAX_THRUST_N 0.01           /* Remote Unit thruster limit [N] */
#define RF_AXIS_FILTER_S 200.0         /* time constant of the spin-axis estimate [s] */
#define RF_WIND_FILTER_S 300.0         /* time constant of the wind-direction estimate [s] */
#define RF_AXIS_LOCK_RAD 0.5           /* rotation that fixes the spin sense [rad] */
#define RF_MIN_TETHERS 3               /* fewer seen: no attitude estimate */
#define RF_TURN_AMPLITUDE 0.5          /* modulation a while turning [-] */
#define RF_HOLD_AMPLITUDE 0.3          /* largest a while holding [-] */
#define RF_HOLD_FULL_ERROR_RAD (40.0 * RF_DEG) /* P gain: a = error / this [rad] */
#define RF_HOLD_INTEGRAL_S 43200.0             /* integral time of the hold loop [s] */
#define RF_TURN_STOP_TOLERANCE_DEG 0.5         /* sail_angle_deg reached within this [deg] */
#define RF_ARC_HALF_WIDTH_DEG 45.0             /* inclined thrust: half width of each arc [deg] */
#define RF_OFF_FRACTION 0.05          /* inclined thrust: voltage fraction off the arcs [-] */
#define RF_MAX_FRACTION 0.98          /* tether voltage / spacecraft potential at most [-] */
#define RF_DAMP_GAIN 0.3              /* voltage modulation of full damping [-] */
#define RF_DAMP_REF_ANGLE 0.02        /* out-of-plane amplitude of full damping [rad] */
#define RF_DAMP_FILTER 3.0            /* low-pass corner / spin rate [-] */
#define RF_DAMP_FILTER_DAMPING 0.7    /* its damping ratio [-] */
#define RF_INITIAL_RESISTANCE_OHM 1e7 /* before the tether current is known [Ohm] */
#define RF_REPORT_EVERY_S 1800.0      /* status message period [s] */

/* Everything that decides the next commands (saved by the state hook). */
static struct {
  int nw;
  int have_prev;                      /* prev_tip holds the last tick's directions */
  double prev_tip[RF_MAX_TETHERS][3]; /* [1] */
  int prev_seen[RF_MAX_TETHERS];      /* prev_tip[w] is valid */
  int sense_locked;                   /* spin sense known */
  double sense_sum;                   /* accumulated rotation along the plane normal [rad] */
  double sense;                       /* +1 / -1: spin axis = sense x plane normal */
  int have_axis;
  double axis[3]; /* spin axis estimate n [1] */
  int have_wind;
  double wind[3];               /* wind direction estimate v^ [1] */
  double block_sum, block_time; /* spin-rate settling block [rad], [s] */
  double prev_block_mean;       /* [rad/s], 0: none */
  double omega_target;          /* [rad/s], 0: not captured */
  double ramp_start_s;          /* < 0: not started */
  double gun_voltage_V;         /* set [V] */
  double resistance_Ohm[RF_MAX_TETHERS];
  int attitude_active;     /* hold/turn loops running */
  double hold_axis[3];     /* held spin axis [1] */
  double hold_integral[3]; /* integral of the hold error [rad s] */
  int turning_mode;        /* the mode of the last tick */
  int turn_done;           /* sail_angle_deg reached in this turn */
  double turn_start_s, turn_start_axis[3];
  int inclined, damping; /* the requests of the last tick */
  double offplane_prev[RF_MAX_TETHERS];
  double offvel_f[RF_MAX_TETHERS], offvel_f_rate[RF_MAX_TETHERS]; /* low-passed [1/s], [1/s^2] */
  double next_report_s;
  double
      hold_full_error_rad; /* hold loop: a = error / this [rad] (parameter hold_full_error_deg) */
  double hold_integral_s;  /* its integral time [s], 0: none (parameter hold_integral_s) */
  int lost_estimate;       /* said that too few tethers are seen */
} rf;

#define RF_STATE_MAGIC 0x52454631u /* "REF1" */
#define RF_STATE_HEADER_BYTES (2 * sizeof(unsigned int))

static double rf_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void rf_cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

static double rf_clamp(double x, double lo, double hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

/* a := a / |a|; returns 0 (a unchanged) if |a| is 0 or not finite. */
static int rf_normalise(double a[3]) {
  const double n = sqrt(rf_dot(a, a));
  if (!(n > 0.0) || !isfinite(n)) return 0;
  a[0] /= n;
  a[1] /= n;
  a[2] /= n;
  return 1;
}

/* The part of a perpendicular to the unit vector n, into out. */
static void rf_perp(const double a[3], const double n[3], double out[3]) {
  const double an = rf_dot(a, n);
  out[0] = a[0] - an * n[0];
  out[1] = a[1] - an * n[1];
  out[2] = a[2] - an * n[2];
}

/* x := unit(x + k (target - x)): a first-order filter of a direction. */
static void rf_filter_direction(double x[3], const double target[3], double k) {
  double y[3];
  y[0] = x[0] + k * (target[0] - x[0]);
  y[1] = x[1] + k * (target[1] - x[1]);
  y[2] = x[2] + k * (target[2] - x[2]);
  if (rf_normalise(y)) memcpy(x, y, sizeof y);
}

/* The axis the turning mode turns the spin axis about (see the header); 0 for mode 0. */
static int rf_turn_axis(int mode, double a[3]) {
  a[0] = a[1] = a[2] = 0.0;
  switch (mode) {
    case 1:
      a[2] = 1.0;
      return 1;
    case -1:
      a[2] = -1.0;
      return 1;
    case 2:
      a[1] = -1.0;
      return 1;
    case -2:
      a[1] = 1.0;
      return 1;
    default:
      return 0;
  }
}

static void rf_say(const char* what) {
  char msg[256];
  double alpha = rf.have_axis && rf.have_wind ? acos(rf_clamp(rf_dot(rf.axis, rf.wind), -1, 1)) : 0;
  snprintf(msg, sizeof msg, "reference: %s; sail angle %.1f deg, spin axis (%.3f %.3f %.3f)", what,
           alpha / RF_DEG, rf.axis[0], rf.axis[1], rf.axis[2]);
  write_message(msg);
}

/* The mode in words, for the messages: the attitude mode and the requests in force. */
static const char* rf_mode_text(void) {
  static const char* turning[] = {"turning -2 (spin axis toward -z)", "turning -1 (toward -y)",
                                  "holding the attitude", "turning +1 (toward +y)",
                                  "turning +2 (toward +z)"};
  static char text[128];
  const int mode =
      rf.turning_mode >= -2 && rf.turning_mode <= 2 && !rf.turn_done ? rf.turning_mode : 0;
  snprintf(text, sizeof text, "%s%s%s", turning[mode + 2], rf.inclined ? ", inclined thrust" : "",
           rf.damping ? ", damping" : "");
  return text;
}

/* Tether w can be used this tick: its tip is seen and it is not cut. Fills u. */
static int rf_seen(int w, double u[3]) {
  if (w == 0 && tether0_cut()) return 0;
  if (!(get_tether_outlet_length(w) > 0.0)) return 0;
  if (get_tether_tip_direction(w, &u[0], &u[1], &u[2]) != VES_OK) return 0;
  return isfinite(u[0]) && isfinite(u[1]) && isfinite(u[2]) && rf_dot(u, u) > 0.5;
}

/* Spin axis from this tick's tips: the normal of the plane they span (the sum of the cross
 * products of successive seen tips), signed by the spin sense. Returns 0 if too few tethers. */
static int rf_estimate_axis(double tip[][3], const int seen[], int n_seen, double normal[3]) {
  int w, first = -1, last = -1;
  normal[0] = normal[1] = normal[2] = 0.0;
  if (n_seen < RF_MIN_TETHERS) return 0;
  for (w = 0; w < rf.nw; ++w) {
    double c[3];
    if (!seen[w]) continue;
    if (first < 0) first = w;
    if (last >= 0) {
      rf_cross(tip[last], tip[w], c);
      normal[0] += c[0];
      normal[1] += c[1];
      normal[2] += c[2];
    }
    last = w;
  }
  {
    double c[3];
    rf_cross(tip[last], tip[first], c);
    normal[0] += c[0];
    normal[1] += c[1];
    normal[2] += c[2];
  }
  return rf_normalise(normal);
}

/* Gun: off until the spin rate has settled (two successive block means within the tolerance;
 * the second is the spin-rate target unless the parameter spin_period_s gives one), then the
 * smoothstep ramp to RF_GUN_VOLTAGE_V over RF_RAMP_S. */
static void rf_gun(double t_s, double dt_s, double mean_omega) {
  double current_A = RF_GUN_CURRENT_A, x;
  if (rf.ramp_start_s < 0.0) {
    rf.block_sum += mean_omega * dt_s;
    rf.block_time += dt_s;
    if (rf.block_time < RF_SETTLE_BLOCK_S) return;
    {
      const double mean = rf.block_sum / rf.block_time;
      const int settled =
          rf.prev_block_mean > 0.0 && fabs(mean - rf.prev_block_mean) <= RF_SETTLE_TOLERANCE * mean;
      rf.prev_block_mean = mean;
      rf.block_sum = rf.block_time = 0.0;
      if (!settled) return;
      double period_s;
      rf.omega_target = ves_get_parameter("spin_period_s", &period_s) == VES_OK && period_s > 0.0
                            ? 2.0 * RF_PI / period_s
                            : mean;
      rf.ramp_start_s = t_s;
      rf_say("spin settled, gun ramping up");
    }
  }
  x = rf_clamp((t_s - rf.ramp_start_s) / RF_RAMP_S, 0.0, 1.0);
  if (rf.gun_voltage_V >= RF_GUN_VOLTAGE_V) return;
  rf.gun_voltage_V = RF_GUN_VOLTAGE_V * x * x * (3.0 - 2.0 * x);
  set_gun_CV(&current_A, &rf.gun_voltage_V);
  if (x >= 1.0) rf.gun_voltage_V = RF_GUN_VOLTAGE_V;
}

/* The steering vector g (unit, in the spin plane) and amplitude a of the attitude loops. */
static double rf_steering(double t_s, double dt_s, double g[3]) {
  const int mode = turning_mode_requested();
  double a_turn[3], target_deg;
  const double alpha = acos(rf_clamp(rf_dot(rf.axis, rf.wind), -1.0, 1.0));
  g[0] = g[1] = g[2] = 0.0;
  if (mode != rf.turning_mode) { /* a new request: start a turn, or hold where we are */
    rf.turning_mode = mode;
    rf.turn_done = 0;
    rf.turn_start_s = t_s;
    memcpy(rf.turn_start_axis, rf.axis, sizeof rf.axis);
    if (mode == 0) {
      memcpy(rf.hold_axis, rf.axis, sizeof rf.axis);
      rf.hold_integral[0] = rf.hold_integral[1] = rf.hold_integral[2] = 0.0;
    }
    rf_say(rf_mode_text());
  }
  if (rf_turn_axis(mode, a_turn) && !rf.turn_done) {
    if (ves_get_parameter("sail_angle_deg", &target_deg) == VES_OK &&
        fabs(alpha / RF_DEG - target_deg) <= RF_TURN_STOP_TOLERANCE_DEG) {
      rf.turn_done = 1; /* hold from here */
      memcpy(rf.hold_axis, rf.axis, sizeof rf.axis);
      rf.hold_integral[0] = rf.hold_integral[1] = rf.hold_integral[2] = 0.0;
      rf_say("sail angle reached, holding");
    } else {
      double dir[3];
      rf_cross(a_turn, rf.axis, dir); /* n turns about a_turn: dn/dt along a_turn x n */
      if (!rf_normalise(dir)) return 0.0;
      memcpy(g, dir, sizeof dir);
      return RF_TURN_AMPLITUDE;
    }
  }
  /* Hold: PI on the error vector (held axis - n, in the spin plane) [rad]. */
  {
    double e[3], u[3], size;
    int i;
    rf_perp(rf.hold_axis, rf.axis, e);
    for (i = 0; i < 3; ++i) {
      if (rf.hold_integral_s > 0.0) rf.hold_integral[i] += e[i] * dt_s;
      u[i] = (e[i] + (rf.hold_integral_s > 0.0 ? rf.hold_integral[i] / rf.hold_integral_s : 0.0)) /
             rf.hold_full_error_rad;
    }
    /* The integral is kept in the spin plane and bounded (anti-windup). */
    rf_perp(rf.hold_integral, rf.axis, rf.hold_integral);
    if (rf.hold_integral_s > 0.0) {
      size = sqrt(rf_dot(rf.hold_integral, rf.hold_integral)) / rf.hold_integral_s /
             rf.hold_full_error_rad;
      if (size > RF_HOLD_AMPLITUDE)
        for (i = 0; i < 3; ++i) rf.hold_integral[i] *= RF_HOLD_AMPLITUDE / size;
    }
    rf_perp(u, rf.axis, u);
    size = sqrt(rf_dot(u, u));
    if (!(size > 0.0)) return 0.0;
    for (i = 0; i < 3; ++i) g[i] = u[i] / size;
    return size < RF_HOLD_AMPLITUDE ? size : RF_HOLD_AMPLITUDE;
  }
}

/* Low-passed out-of-plane velocity of tip w about the axis (see the header) [1/s]. */
static double rf_offplane_velocity(int w, const double u[3], int was_seen, double dt_s,
                                   double omega) {
  const double offplane = rf_dot(u, rf.axis);
  const double v = was_seen ? (offplane - rf.offplane_prev[w]) / dt_s : 0.0;
  double wc = RF_DAMP_FILTER * fabs(omega);
  if (wc * dt_s > 0.5) wc = 0.5 / dt_s; /* semi-implicit Euler stays stable */
  if (!was_seen) rf.offvel_f[w] = rf.offvel_f_rate[w] = 0.0;
  rf.offplane_prev[w] = offplane;
  rf.offvel_f_rate[w] += dt_s * (wc * wc * (v - rf.offvel_f[w]) -
                                 2.0 * RF_DAMP_FILTER_DAMPING * wc * rf.offvel_f_rate[w]);
  rf.offvel_f[w] += dt_s * rf.offvel_f_rate[w];
  return rf.offvel_f[w];
}

void flight_init(void) {
  double current_A = RF_GUN_CURRENT_A;
  int w;
  memset(&rf, 0, sizeof rf);
  rf.nw = ves_get_tether_count();
  if (rf.nw > RF_MAX_TETHERS) {
    write_message("reference: too many tethers, only the first 256 are controlled");
    rf.nw = RF_MAX_TETHERS;
  }
  rf.sense = 1.0;
  rf.ramp_start_s = -1.0;
  rf.hold_full_error_rad = RF_HOLD_FULL_ERROR_RAD;
  rf.hold_integral_s = RF_HOLD_INTEGRAL_S;
  {
    double v;
    if (ves_get_parameter("hold_full_error_deg", &v) == VES_OK && v > 0.0)
      rf.hold_full_error_rad = v * RF_DEG;
    if (ves_get_parameter("hold_integral_s", &v) == VES_OK && v >= 0.0) rf.hold_integral_s = v;
  }
  set_gun_CV(&current_A, &rf.gun_voltage_V); /* 0 V until the rig spins */
  for (w = 0; w < rf.nw; ++w) {
    rf.resistance_Ohm[w] = RF_INITIAL_RESISTANCE_OHM;
    set_resistance(w, &rf.resistance_Ohm[w]);
  }
  write_message(
      "reference: gun off until the spin settles; then attitude hold, turning, "
      "inclined thrust and damping on request");
}

void flight_step(void) {
  const double dt_s = ves_get_dt_flightalgo(), t_s = get_time();
  double tip[RF_MAX_TETHERS][3];
  double omega[RF_MAX_TETHERS]; /* [rad/s] */
  int seen[RF_MAX_TETHERS];
  double normal[3], rotation[3] = {0.0, 0.0, 0.0};
  double mean_omega = 0.0, g[3] = {0.0, 0.0, 0.0}, e1[3] = {0.0, 0.0, 0.0};
  double amplitude = 0.0, alpha = 0.0, cos_alpha = 1.0;
  double n_sw, v_sw[3], scpot_V;
  int w, n_seen = 0, n_rates = 0, have_e1 = 0;

  if (!(dt_s > 0.0)) return;
  for (w = 0; w < rf.nw; ++w) n_seen += seen[w] = rf_seen(w, tip[w]);

  /* Spin axis, spin sense and per-tether rates. */
  if (rf_estimate_axis(tip, seen, n_seen, normal)) {
    for (w = 0; w < rf.nw; ++w) {
      double c[3];
      if (!seen[w] || !rf.prev_seen[w] || !rf.have_prev) continue;
      rf_cross(rf.prev_tip[w], tip[w], c);
      rotation[0] += c[0] / n_seen;
      rotation[1] += c[1] / n_seen;
      rotation[2] += c[2] / n_seen;
    }
    if (!rf.sense_locked) {
      rf.sense_sum += rf_dot(rotation, normal);
      if (fabs(rf.sense_sum) > RF_AXIS_LOCK_RAD) {
        rf.sense_locked = 1;
        rf.sense = rf.sense_sum > 0.0 ? 1.0 : -1.0;
      }
    }
    normal[0] *= rf.sense;
    normal[1] *= rf.sense;
    normal[2] *= rf.sense;
    if (!rf.have_axis) {
      memcpy(rf.axis, normal, sizeof normal);
      rf.have_axis = 1;
    } else {
      rf_filter_direction(rf.axis, normal, dt_s / RF_AXIS_FILTER_S);
    }
    rf.lost_estimate = 0;
  } else if (!rf.lost_estimate) {
    rf.lost_estimate = 1;
    write_message("reference: fewer than 3 Remote Units seen, attitude control suspended");
  }
  for (w = 0; w < rf.nw; ++w) {
    double c[3];
    omega[w] = 0.0;
    if (!seen[w] || !rf.prev_seen[w] || !rf.have_prev || !rf.have_axis) continue;
    rf_cross(rf.prev_tip[w], tip[w], c);
    omega[w] = atan2(rf_dot(c, rf.axis), rf_dot(rf.prev_tip[w], tip[w])) / dt_s;
    mean_omega += omega[w];
    ++n_rates;
  }
  if (n_rates > 0) mean_omega /= n_rates;

  /* Wind direction from the ion detector (kept when a reading is missing). */
  if (get_solar_wind(&n_sw, &v_sw[0], &v_sw[1], &v_sw[2]) == VES_OK && rf_normalise(v_sw)) {
    if (!rf.have_wind) memcpy(rf.wind, v_sw, sizeof v_sw);
    rf.have_wind = 1;
    rf_filter_direction(rf.wind, v_sw, dt_s / RF_WIND_FILTER_S);
  }

  if (n_rates > 0 && rf.sense_locked) rf_gun(t_s, dt_s, mean_omega);

  /* Spin rate by the Remote Unit thrusters. */
  for (w = 0; w < rf.nw && rf.omega_target != 0.0; ++w) {
    const double length_m = get_tether_outlet_length(w);
    if (omega[w] == 0.0 || !(length_m > 0.0)) continue;
    set_thrust_scalar(w, rf_clamp(-(RF_EFFECTIVE_TIP_MASS_KG / RF_SPIN_TIME_CONSTANT_S) * length_m *
                                      (omega[w] - rf.omega_target),
                                  -RF_MAX_THRUST_N, RF_MAX_THRUST_N));
  }

  /* Attitude loops, from the start of the gun ramp. */
  if (rf.ramp_start_s >= 0.0 && rf.have_axis && rf.have_wind && !rf.lost_estimate) {
    if (!rf.attitude_active) {
      rf.attitude_active = 1;
      rf.turning_mode = 0;
      memcpy(rf.hold_axis, rf.axis, sizeof rf.axis);
    }
    amplitude = rf_steering(t_s, dt_s, g);
    alpha = acos(rf_clamp(rf_dot(rf.axis, rf.wind), -1.0, 1.0));
    cos_alpha = cos(alpha) > 0.2 ? cos(alpha) : 0.2;
    rf_perp(rf.wind, rf.axis, e1);
    have_e1 = rf_normalise(e1) && alpha > 0.5 * RF_DEG;
  }
  {
    const int inclined = inclined_thrust_maximisation_mode_requested();
    const int damping = damping_mode_requested();
    if (rf.attitude_active && (inclined != rf.inclined || damping != rf.damping)) {
      rf.inclined = inclined;
      rf.damping = damping;
      rf_say(inclined ? (damping ? "inclined thrust on, damping on" : "inclined thrust on")
                      : (damping ? "inclined thrust off, damping on" : "inclined thrust off"));
    }
  }
  if (rf.attitude_active && t_s >= rf.next_report_s) {
    rf.next_report_s = t_s + RF_REPORT_EVERY_S;
    rf_say(rf_mode_text());
  }

  /* Tether voltages: fraction x_w of the spacecraft potential, set by the potentiometers. */
  scpot_V = get_scpot();
  if (!(scpot_V > 0.0)) scpot_V = rf.gun_voltage_V;
  for (w = 0; w < rf.nw && rf.attitude_active; ++w) {
    const double potdrop_V = get_potdrop(w);
    double t_in[3], c[3], x, s, drop_V;
    const double offvel =
        rf_offplane_velocity(w, tip[w], seen[w] && rf.prev_seen[w], dt_s, rf.omega_target);
    if (!seen[w]) continue;
    rf_perp(tip[w], rf.axis, t_in);
    if (!rf_normalise(t_in)) continue;
    rf_cross(t_in, rf.wind, c);
    s = rf_clamp(rf_dot(c, g) / cos_alpha, -1.0, 1.0);
    if (rf.inclined && have_e1) {
      const int on = fabs(rf_dot(t_in, e1)) >= cos(RF_ARC_HALF_WIDTH_DEG * RF_DEG);
      x = (on ? 1.0 : RF_OFF_FRACTION) + amplitude * s / (1.0 + amplitude);
    } else {
      x = (1.0 + amplitude * s) / (1.0 + RF_TURN_AMPLITUDE);
    }
    if (rf.damping && rf.omega_target != 0.0) {
      const double wind_side = rf_dot(rf.wind, rf.axis) >= 0.0 ? 1.0 : -1.0;
      const double v_ref = fabs(rf.omega_target) * RF_DAMP_REF_ANGLE;
      x -= RF_DAMP_GAIN * rf_clamp(wind_side * offvel / v_ref, -1.0, 1.0) * x;
    }
    x = rf_clamp(x, RF_OFF_FRACTION, RF_MAX_FRACTION);
    drop_V = scpot_V * (1.0 - x);
    /* Tether current from the last setting (unknown before a drop shows: keep R). */
    if (potdrop_V > 0.0 && rf.resistance_Ohm[w] > 0.0 && drop_V > 0.0)
      rf.resistance_Ohm[w] = drop_V / (potdrop_V / rf.resistance_Ohm[w]);
    set_resistance(w, &rf.resistance_Ohm[w]);
  }

  for (w = 0; w < rf.nw; ++w) {
    rf.prev_seen[w] = seen[w];
    if (seen[w]) memcpy(rf.prev_tip[w], tip[w], sizeof tip[w]);
  }
  rf.have_prev = 1;
}

size_t flight_state_size(void) {
  return RF_STATE_HEADER_BYTES + sizeof rf;
}

int flight_state_save(void* buf, size_t size) {
  const unsigned int header[2] = {RF_STATE_MAGIC, (unsigned int)sizeof rf};
  if (buf == NULL || size != flight_state_size()) return -1;
  memcpy(buf, header, sizeof header);
  memcpy((unsigned char*)buf + sizeof header, &rf, sizeof rf);
  return 0;
}

int flight_state_restore(const void* buf, size_t size) {
  unsigned int header[2];
  if (buf == NULL || size != flight_state_size()) return -1;
  memcpy(header, buf, sizeof header);
  if (header[0] != RF_STATE_MAGIC || header[1] != (unsigned int)sizeof rf) return -2;
  memcpy(&rf, (const unsigned char*)buf + sizeof header, sizeof rf);
  return 0;
}
