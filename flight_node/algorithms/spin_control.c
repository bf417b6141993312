/*
 * spin_control.c -- an example E-sail flight algorithm that
 *   1. holds the spin rate with the Remote Unit thrusters (set_thrust_scalar), using the spin
 *      rate estimated from successive camera tip directions,
 *   2. brings the electron gun voltage up smoothly once the rig spins steadily, and
 *   3. damps the tethers' out-of-plane oscillations -- the collective coning mode and each
 *      tether's own -- by modulating the tethers' voltages through their potentiometers
 *      (set_resistance).
 *
 * Spin rate. Between ticks the tip direction u_w of tether w turns by the angle
 *   dphi_w = atan2((u_prev x u) . n, u_prev . u)
 * about the spin axis n, so omega_w = dphi_w / dt. n is the direction of the accumulated mean
 * rotation sum <u_prev x u>, fixed once that has turned by SC_AXIS_ROTATION_RAD (a rig spun up
 * from rest turns by less than the camera noise in its first ticks); it is a sign reference
 * afterwards. The target is the rate captured after the spin-up (below), or
 * SC_TARGET_SPIN_PERIOD_S if positive. Each Remote Unit thruster pushes with
 *   F_w = -(m_eff / tau) L_w (omega_w - omega_target),   |F_w| <= SC_MAX_THRUST_N,
 * i.e. the torque F_w L_w changes the tether's angular momentum m_eff L_w^2 omega_w with time
 * constant tau. Using each tether's own rate also damps in-plane (leading/trailing) swinging.
 *
 * Target capture. The rig may start at rest and be spun up by the sim (t_forced_spinup), so the
 * rate of the first ticks is not the rate to hold: the target is captured only once the mean
 * rate (over the attached tethers) has settled -- two successive SC_SETTLE_BLOCK_S block means
 * within SC_SETTLE_TOLERANCE -- as its mean over the following SC_CAPTURE_TIME_S, which
 * averages out the tethers' in-plane swinging. Until then the thrusters are off. (Capturing the
 * first measured rate, as an earlier version did, made the controller brake the spin-up: it
 * held a ~7000 s period.) Tethers cut at the root (tether0_cut(), or a root direction the
 * camera no longer sees) are left out of every estimate and get no commands.
 *
 * Voltage ramp. The solar wind pushes every tether along the wind with a force roughly
 * proportional to the tether's voltage (Janhunen 2009: dF/dz ~ (V0 - V1)). Switched on at once,
 * this step load starts the collective coning mode: all Remote Units swing along the wind
 * relative to the hub at about the spin rate (out-of-plane restoring force T/L = m Omega^2 per
 * Remote Unit), between no cone and twice the equilibrium cone, and nothing in the rig damps
 * it; a sail charged before it spins has no tension to carry the force at all and goes slack.
 * So the gun stays at 0 V until the spin rate has settled (the capture test above; at the
 * latest at SC_RAMP_LATEST_START_S), then follows V = SC_GUN_VOLTAGE_V S(t / SC_VOLTAGE_RAMP_S)
 * with the smoothstep S(x) = x^2 (3 - 2 x). A ramp of about one coning period leaves little
 * oscillation for the damping below.
 *
 * Voltage damping. Let s_w = u_w . n be the tip's out-of-plane displacement, <ds/dt> the
 * common (coning) velocity and v_w = ds_w/dt - <ds/dt> tether w's own; sigma = sign(v_sw . n)
 * is the wind's side. Where the Remote Units move downwind (sigma v > 0) the potentiometer drop
 * is made larger (lower voltage, less push), where they move upwind smaller, so the wind does
 * negative work on the oscillation:
 *   dV_w = SC_BASE_DROP_FRACTION V_gun (1 + clamp(SC_CONE_GAIN x_c + SC_DAMP_GAIN x_w, +-M)),
 *   x_c = clamp(sigma <ds/dt> / v_c, -1, 1),  x_w = clamp(sigma v_w / v_d, -1, 1),
 * v_c = omega SC_CONE_REF_ANGLE, v_d = omega SC_DAMP_REF_ANGLE (viscous-like below those
 * amplitudes, saturated above), M = SC_MAX_MODULATION < 1 keeps every drop positive.
 * The velocities are low-passed (second order, corner SC_FILTER_BANDWIDTH omega, damping
 * SC_FILTER_DAMPING) before use. This is needed, not cosmetic: the force acts along the whole
 * tether, the sensor sees only its tip, and in the tethers' first string mode (for 20 km
 * tethers at ~7.7 omega) the tip moves against the bulk of the tether, so raw tip-velocity
 * feedback pumps that mode (it grew until the tethers went slack). Beyond the filter's corner
 * the lag exceeds 90 degrees and turns that feedback into damping, while the coning mode at
 * omega is lagged by only ~30 degrees. (The root direction would be the sensor matched to a
 * distributed force, but under the sail load it mostly follows the root tension's radial
 * ringing, and feeding that back made the ringing grow.)
 * The resistance follows from the tether current estimated as I_w = potdrop_w / R_w(previous).
 * Turning and inclined-thrust modes are not implemented by this example.
 *
 * State hook. Every static variable below is saved by flight_state_save() (sc_state_transfer
 * is the one description of the layout), so a checkpointed run restored in another process
 * issues bitwise the same commands as an uninterrupted one.
 */
#include <math.h>
#include <string.h>

#include "vesflight.h"

#define SC_MAX_TETHERS 256
#define SC_GUN_VOLTAGE_V 20e3          /* [V] */
#define SC_GUN_CURRENT_A 0.02          /* [A] (20 kV x 20 mA = 400 W, the power limit) */
#define SC_EFFECTIVE_TIP_MASS_KG 0.35  /* Remote Unit + a share of the tether [kg] */
#define SC_SPIN_TIME_CONSTANT_S 2000.0 /* tau of the spin-rate loop [s] */
#define SC_MAX_THRUST_N 0.01           /* Remote Unit thruster limit [N] */
#define SC_TARGET_SPIN_PERIOD_S 0.0    /* > 0: hold this period; else the initial rate [s] */
#define SC_BASE_DROP_FRACTION 0.25     /* nominal potentiometer drop / gun voltage [-] */
#define SC_DAMP_GAIN 0.9               /* relative drop modulation [-], below 1 */
#define SC_DAMP_REF_ANGLE 0.02         /* out-of-plane amplitude of full modulation [rad] */
#define SC_INITIAL_RESISTANCE_OHM 1e7  /* before the tether current is known [Ohm] */
#define SC_SETTLE_BLOCK_S 200.0        /* block of the settling test [s] */
#define SC_SETTLE_TOLERANCE 0.03       /* relative change of successive block means [-] */
#define SC_CAPTURE_TIME_S 1500.0       /* averaging time of the captured target rate [s] */
#define SC_VOLTAGE_RAMP_S 2500.0       /* smoothstep 0 -> SC_GUN_VOLTAGE_V once spun up [s] */
#define SC_RAMP_LATEST_START_S 3000.0  /* start the ramp by then even if not settled [s] */
#define SC_CONE_GAIN 0.8               /* relative drop modulation of the coning mode [-] */
#define SC_CONE_REF_ANGLE 0.02         /* coning amplitude of full modulation [rad] */
#define SC_AXIS_ROTATION_RAD 0.5       /* accumulated rotation that fixes the spin axis [rad] */
#define SC_FILTER_BANDWIDTH 3.0        /* low pass of the velocities: omega_c / spin rate [-] */
#define SC_FILTER_DAMPING 0.7          /* its damping ratio [-] */
#define SC_MAX_MODULATION 0.9          /* |relative drop modulation| <= this, below 1 [-] */

static int sc_nw;
static int sc_have_prev;
static int sc_have_axis;
static double sc_axis[3];
static double sc_axis_sum[3];   /* accumulated mean rotation vector of the tips [rad] */
static double sc_omega_target;  /* [rad/s] */
static double sc_gun_voltage_V; /* actually set [V] */
static double sc_prev_tip[SC_MAX_TETHERS][3];
static double sc_prev_offplane[SC_MAX_TETHERS];
static int sc_have_prev_offplane[SC_MAX_TETHERS]; /* sc_prev_offplane[w] is from the last tick */
static double sc_offvel_filtered[SC_MAX_TETHERS]; /* low-passed out-of-plane velocity [1/s] */
static double sc_offvel_filtered_rate[SC_MAX_TETHERS]; /* its time derivative [1/s^2] */
static double sc_resistance_Ohm[SC_MAX_TETHERS];
static double sc_block_sum, sc_block_time;     /* integral of the mean rate [rad], time [s] */
static double sc_prev_block_mean;              /* [rad/s], 0: none yet */
static int sc_capturing;                       /* settled: averaging the target */
static double sc_capture_sum, sc_capture_time; /* [rad], [s] */
static int sc_root_seen[SC_MAX_TETHERS];       /* the camera has seen root w */
static double sc_ramp_start_s;                 /* start of the voltage ramp [s], < 0: not yet */
static int sc_ramp_done;                       /* the gun is at SC_GUN_VOLTAGE_V */

/* State layout (native byte order): header {magic, version, Nw} (unsigned int each), then the
 * variables in the order of sc_state_transfer(): scalars, then each per-tether array for
 * w = 0..Nw-1. */
#define SC_STATE_MAGIC 0x53435354u /* "SCST" */
#define SC_STATE_VERSION 1u
#define SC_STATE_HEADER_BYTES (3 * sizeof(unsigned int))

/* Moves the n bytes of the variable at var to out + *offset (save, out non-NULL) or from
 * in + *offset (restore, in non-NULL); both NULL only counts. Advances *offset. */
static void sc_transfer_bytes(unsigned char* out, const unsigned char* in, size_t* offset,
                              void* var, size_t n) {
  if (out != NULL) memcpy(out + *offset, var, n);
  if (in != NULL) memcpy(var, in + *offset, n);
  *offset += n;
}

/* Saves every state variable but Nw (it is in the header) for nw tethers to out, or restores
 * them from in, after the header; returns the total state size [bytes] (both NULL: only it). */
static size_t sc_state_transfer(unsigned char* out, const unsigned char* in, int nw) {
  size_t at = SC_STATE_HEADER_BYTES;
  const size_t n = (size_t)nw;
#define SC_TRANSFER(var, count) \
  sc_transfer_bytes(out, in, &at, (void*)(var), (count) * sizeof *(var))
  SC_TRANSFER(&sc_have_prev, 1);
  SC_TRANSFER(&sc_have_axis, 1);
  SC_TRANSFER(sc_axis, 3);
  SC_TRANSFER(sc_axis_sum, 3);
  SC_TRANSFER(&sc_omega_target, 1);
  SC_TRANSFER(&sc_gun_voltage_V, 1);
  SC_TRANSFER(&sc_block_sum, 1);
  SC_TRANSFER(&sc_block_time, 1);
  SC_TRANSFER(&sc_prev_block_mean, 1);
  SC_TRANSFER(&sc_capturing, 1);
  SC_TRANSFER(&sc_capture_sum, 1);
  SC_TRANSFER(&sc_capture_time, 1);
  SC_TRANSFER(&sc_ramp_start_s, 1);
  SC_TRANSFER(&sc_ramp_done, 1);
  SC_TRANSFER(sc_prev_tip, n); /* n rows of 3 doubles */
  SC_TRANSFER(sc_prev_offplane, n);
  SC_TRANSFER(sc_have_prev_offplane, n);
  SC_TRANSFER(sc_offvel_filtered, n);
  SC_TRANSFER(sc_offvel_filtered_rate, n);
  SC_TRANSFER(sc_resistance_Ohm, n);
  SC_TRANSFER(sc_root_seen, n);
#undef SC_TRANSFER
  return at;
}

static double sc_dot(const double a[3], const double b[3]) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

static void sc_cross(const double a[3], const double b[3], double out[3]) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

static double sc_clamp(double x, double lo, double hi) {
  return x < lo ? lo : (x > hi ? hi : x);
}

/* Tether w still attached at its root: not tether0_cut(), and the camera has not lost a root
 * direction it saw before (a sensor suite without root directions counts as attached). */
static int sc_attached(int w) {
  double r[3];
  int seen;
  if (w == 0 && tether0_cut()) return 0;
  seen = get_tether_root_direction(w, &r[0], &r[1], &r[2]) == VES_OK && sc_dot(r, r) > 0.25;
  if (seen) sc_root_seen[w] = 1;
  return seen || !sc_root_seen[w];
}

/* Target capture (see the header): feeds the mean rate of one tick of dt_s; returns 1 and sets
 * *target once captured. Block means over SC_SETTLE_BLOCK_S; the rate has settled when two
 * successive block means differ by at most SC_SETTLE_TOLERANCE; the target is then the mean
 * over the next SC_CAPTURE_TIME_S (it averages the tethers' swinging out). */
static int sc_capture_target(double mean_omega, double dt_s, double* target) {
  sc_block_sum += mean_omega * dt_s;
  sc_block_time += dt_s;
  if (sc_capturing) {
    sc_capture_sum += mean_omega * dt_s;
    sc_capture_time += dt_s;
    if (sc_capture_time < SC_CAPTURE_TIME_S) return 0;
    *target = sc_capture_sum / sc_capture_time;
    return *target > 0.0;
  }
  if (sc_block_time >= SC_SETTLE_BLOCK_S) {
    const double block_mean = sc_block_sum / sc_block_time;
    if (sc_prev_block_mean > 0.0 &&
        fabs(block_mean - sc_prev_block_mean) <= SC_SETTLE_TOLERANCE * block_mean)
      sc_capturing = 1;
    sc_prev_block_mean = block_mean;
    sc_block_sum = sc_block_time = 0.0;
  }
  return 0;
}

void flight_init(void) {
  double current_A = SC_GUN_CURRENT_A;
  int w;
  sc_gun_voltage_V = 0.0; /* the ramp brings it up once the rig spins */
  sc_ramp_start_s = -1.0;
  sc_ramp_done = 0;
  sc_nw = ves_get_tether_count();
  if (sc_nw > SC_MAX_TETHERS) {
    write_message("spin_control: too many tethers, only the first 256 are controlled");
    sc_nw = SC_MAX_TETHERS;
  }
  sc_have_prev = 0;
  sc_have_axis = 0;
  sc_axis_sum[0] = sc_axis_sum[1] = sc_axis_sum[2] = 0.0;
  sc_omega_target = 0.0;
  sc_block_sum = sc_block_time = sc_prev_block_mean = 0.0;
  sc_capturing = 0;
  sc_capture_sum = sc_capture_time = 0.0;
  set_gun_CV(&current_A, &sc_gun_voltage_V);
  for (w = 0; w < sc_nw; ++w) {
    sc_resistance_Ohm[w] = SC_INITIAL_RESISTANCE_OHM;
    sc_root_seen[w] = 0;
    set_resistance(w, &sc_resistance_Ohm[w]);
  }
  write_message(
      "spin_control: gun off until the rig spins, then ramped up; holding the spin rate, "
      "damping by tether voltages");
}

void flight_step(void) {
  const double dt_s = ves_get_dt_flightalgo();
  double tip[SC_MAX_TETHERS][3];
  double omega[SC_MAX_TETHERS];  /* [rad/s] per tether */
  double offvel[SC_MAX_TETHERS]; /* [1/s] out-of-plane velocity of u . n (then filtered) */
  int attached[SC_MAX_TETHERS];
  double mean_cross[3] = {0.0, 0.0, 0.0};
  double mean_offvel = 0.0, mean_omega = 0.0, wind_side, v_ref, v_ref_cone, x_cone;
  double n_sw, v_sw[3];
  int w, n_attached = 0;

  if (!(dt_s > 0.0)) return;
  for (w = 0; w < sc_nw; ++w) {
    attached[w] =
        sc_attached(w) && get_tether_tip_direction(w, &tip[w][0], &tip[w][1], &tip[w][2]) == VES_OK;
    n_attached += attached[w];
  }
  if (n_attached == 0) return;
  if (!sc_have_prev) {
    for (w = 0; w < sc_nw; ++w) {
      if (!attached[w]) continue;
      sc_prev_tip[w][0] = tip[w][0];
      sc_prev_tip[w][1] = tip[w][1];
      sc_prev_tip[w][2] = tip[w][2];
    }
    sc_have_prev = 1;
    return;
  }

  /* Spin axis: the direction of the accumulated mean rotation of the tip directions, fixed
   * once that rotation exceeds SC_AXIS_ROTATION_RAD (a single tick of a rig starting at rest
   * turns by less than the camera noise). */
  if (!sc_have_axis) {
    double norm;
    for (w = 0; w < sc_nw; ++w) {
      double c[3];
      if (!attached[w]) continue;
      sc_cross(sc_prev_tip[w], tip[w], c);
      mean_cross[0] += c[0] / n_attached;
      mean_cross[1] += c[1] / n_attached;
      mean_cross[2] += c[2] / n_attached;
    }
    sc_axis_sum[0] += mean_cross[0];
    sc_axis_sum[1] += mean_cross[1];
    sc_axis_sum[2] += mean_cross[2];
    norm = sqrt(sc_dot(sc_axis_sum, sc_axis_sum));
    for (w = 0; w < sc_nw; ++w) {
      if (!attached[w]) continue;
      sc_prev_tip[w][0] = tip[w][0];
      sc_prev_tip[w][1] = tip[w][1];
      sc_prev_tip[w][2] = tip[w][2];
    }
    if (!(norm > SC_AXIS_ROTATION_RAD)) return; /* not spinning (enough) yet */
    sc_axis[0] = sc_axis_sum[0] / norm;
    sc_axis[1] = sc_axis_sum[1] / norm;
    sc_axis[2] = sc_axis_sum[2] / norm;
    sc_have_axis = 1;
    for (w = 0; w < sc_nw; ++w) sc_have_prev_offplane[w] = 0;
    return; /* the rates start with the next tick */
  }

  /* Per-tether spin rate and raw out-of-plane velocity (attached tethers only). */
  for (w = 0; w < sc_nw; ++w) {
    double c[3], offplane;
    omega[w] = offvel[w] = 0.0;
    if (!attached[w]) {
      sc_have_prev_offplane[w] = 0;
      continue;
    }
    sc_cross(sc_prev_tip[w], tip[w], c);
    omega[w] = atan2(sc_dot(c, sc_axis), sc_dot(sc_prev_tip[w], tip[w])) / dt_s;
    offplane = sc_dot(tip[w], sc_axis);
    if (sc_have_prev_offplane[w]) {
      offvel[w] = (offplane - sc_prev_offplane[w]) / dt_s;
    } else {
      sc_offvel_filtered[w] = sc_offvel_filtered_rate[w] = 0.0;
    }
    sc_prev_offplane[w] = offplane;
    sc_have_prev_offplane[w] = 1;
    mean_omega += omega[w];
  }
  mean_omega /= n_attached;

  /* Low pass of the out-of-plane velocities (see the header): y'' + 2 zeta wc y' + wc^2 y =
   * wc^2 v, semi-implicit Euler (wc dt <= 0.5 keeps it stable); then the common and the
   * per-tether parts. */
  {
    double wc = SC_FILTER_BANDWIDTH * fabs(sc_omega_target != 0.0 ? sc_omega_target : mean_omega);
    if (wc * dt_s > 0.5) wc = 0.5 / dt_s;
    for (w = 0; w < sc_nw; ++w) {
      if (!attached[w]) continue;
      sc_offvel_filtered_rate[w] +=
          dt_s * (wc * wc * (offvel[w] - sc_offvel_filtered[w]) -
                  2.0 * SC_FILTER_DAMPING * wc * sc_offvel_filtered_rate[w]);
      sc_offvel_filtered[w] += dt_s * sc_offvel_filtered_rate[w];
      offvel[w] = sc_offvel_filtered[w];
      mean_offvel += offvel[w];
    }
  }
  mean_offvel /= n_attached;
  for (w = 0; w < sc_nw; ++w)
    if (attached[w]) offvel[w] -= mean_offvel;

  /* Target: a fixed period, or the rate once it has settled after the spin-up. The settling
   * test also runs with a fixed period: it starts the voltage ramp. */
  if (sc_omega_target == 0.0 || !sc_capturing) {
    double captured = 0.0;
    if (sc_capture_target(mean_omega, dt_s, &captured) && sc_omega_target == 0.0)
      sc_omega_target = captured;
    if (SC_TARGET_SPIN_PERIOD_S > 0.0)
      sc_omega_target = 6.283185307179586 / SC_TARGET_SPIN_PERIOD_S;
  }

  /* 2. Gun voltage: 0 until the rig spins steadily, then the smoothstep ramp. */
  if (!sc_ramp_done) {
    const double t_s = get_time();
    if (sc_ramp_start_s < 0.0 && (sc_capturing || t_s >= SC_RAMP_LATEST_START_S))
      sc_ramp_start_s = t_s;
    if (sc_ramp_start_s >= 0.0) {
      const double x = sc_clamp((t_s - sc_ramp_start_s) / SC_VOLTAGE_RAMP_S, 0.0, 1.0);
      double current_A = SC_GUN_CURRENT_A;
      sc_gun_voltage_V = SC_GUN_VOLTAGE_V * x * x * (3.0 - 2.0 * x);
      set_gun_CV(&current_A, &sc_gun_voltage_V);
      if (x >= 1.0) {
        sc_ramp_done = 1;
        write_message("spin_control: gun at full voltage");
      }
    }
  }

  /* 1. Spin-rate hold by the Remote Unit thrusters (off until the target is known). */
  for (w = 0; w < sc_nw && sc_omega_target != 0.0; ++w) {
    const double length_m = get_tether_outlet_length(w);
    double thrust_N;
    if (!attached[w] || !(length_m > 0.0)) continue;
    thrust_N = -(SC_EFFECTIVE_TIP_MASS_KG / SC_SPIN_TIME_CONSTANT_S) * length_m *
               (omega[w] - sc_omega_target);
    set_thrust_scalar(w, sc_clamp(thrust_N, -SC_MAX_THRUST_N, SC_MAX_THRUST_N));
  }

  /* 3. Out-of-plane damping by the potentiometers: the coning mode and each tether's own. */
  v_ref = fabs(sc_omega_target != 0.0 ? sc_omega_target : mean_omega) * SC_DAMP_REF_ANGLE;
  wind_side = 1.0;
  if (get_solar_wind(&n_sw, &v_sw[0], &v_sw[1], &v_sw[2]) == VES_OK)
    wind_side = sc_dot(v_sw, sc_axis) >= 0.0 ? 1.0 : -1.0;
  v_ref_cone = fabs(sc_omega_target != 0.0 ? sc_omega_target : mean_omega) * SC_CONE_REF_ANGLE;
  x_cone = v_ref_cone > 0.0 ? sc_clamp(wind_side * mean_offvel / v_ref_cone, -1.0, 1.0) : 0.0;
  for (w = 0; w < sc_nw; ++w) {
    const double potdrop_V = get_potdrop(w);
    double x = 0.0, drop_V;
    if (!attached[w]) continue;
    if (v_ref > 0.0) x = sc_clamp(wind_side * offvel[w] / v_ref, -1.0, 1.0);
    drop_V = SC_BASE_DROP_FRACTION * sc_gun_voltage_V *
             (1.0 + sc_clamp(SC_CONE_GAIN * x_cone + SC_DAMP_GAIN * x, -SC_MAX_MODULATION,
                             SC_MAX_MODULATION));
    /* Tether current from the last setting; unknown (no drop) or no drop wanted (gun still
     * at 0 V) -> keep the resistance (a 0 Ohm setting would never show a current again). */
    if (potdrop_V > 0.0 && sc_resistance_Ohm[w] > 0.0 && drop_V > 0.0) {
      const double current_A = potdrop_V / sc_resistance_Ohm[w];
      sc_resistance_Ohm[w] = drop_V / current_A;
    }
    set_resistance(w, &sc_resistance_Ohm[w]);
  }

  for (w = 0; w < sc_nw; ++w) {
    if (!attached[w]) continue;
    sc_prev_tip[w][0] = tip[w][0];
    sc_prev_tip[w][1] = tip[w][1];
    sc_prev_tip[w][2] = tip[w][2];
  }
}

size_t flight_state_size(void) {
  return sc_state_transfer(NULL, NULL, sc_nw);
}

int flight_state_save(void* buf, size_t size) {
  unsigned int header[3];
  if (buf == NULL || size != flight_state_size()) return -1;
  header[0] = SC_STATE_MAGIC;
  header[1] = SC_STATE_VERSION;
  header[2] = (unsigned int)sc_nw;
  memcpy(buf, header, sizeof header);
  sc_state_transfer((unsigned char*)buf, NULL, sc_nw);
  return 0;
}

int flight_state_restore(const void* buf, size_t size) {
  unsigned int header[3];
  if (buf == NULL || size < SC_STATE_HEADER_BYTES) return -1;
  memcpy(header, buf, sizeof header);
  if (header[0] != SC_STATE_MAGIC || header[1] != SC_STATE_VERSION) return -2;
  if (header[2] > SC_MAX_TETHERS) return -3;
  if (size != sc_state_transfer(NULL, NULL, (int)header[2])) return -1;
  /* Valid: only now is anything changed. */
  sc_nw = (int)header[2];
  sc_state_transfer(NULL, (const unsigned char*)buf, sc_nw);
  return 0;
}
