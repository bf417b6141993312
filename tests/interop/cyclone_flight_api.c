/*
 * cyclone_flight_api.c -- vesflight.h on Cyclone DDS's generated types (cyclone_flight_api.h).
 * Each function mirrors its namesake in flight_node/src/flight_api.cpp; the clamps mirror
 * idl/hardware_clamp.hpp, spelled with the same comparisons (std::min, std::clamp) so the
 * values are bitwise the same.
 */
#include "cyclone_flight_api.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vesflight.h"

#define MAX_MESSAGE_BYTES 255 /* idl/messages.hpp kMaxMessageBytes */
#define REEL_SPEED_CHANGE 3   /* reel modes of idl/messages.hpp */
#define REEL_LENGTH_CHANGE 4

/* The tick being served; all NULL outside cfa_run_tick(). */
static const ves_idl_Sensors* t_sensors;
static const ves_idl_HardwareLimits* t_limits;
static struct cfa_answer* t_answer;
static int t_out_of_memory;

/* ---- helpers ---------------------------------------------------------------------------- */

static double min_of(double a, double b) { /* std::min(a, b) */
  return b < a ? b : a;
}
static double max_of(double a, double b) { /* std::max(a, b) */
  return a < b ? b : a;
}
static double clamp_to(double v, double lo, double hi) { /* std::clamp(v, lo, hi) */
  return v < lo ? lo : (hi < v ? hi : v);
}

static const ves_idl_TetherSensors* tether(int w) {
  if (t_sensors == NULL || w < 0 || (uint32_t)w >= t_sensors->tethers._length) return NULL;
  return &t_sensors->tethers._buffer[w];
}

static int tether_error(void) {
  return t_sensors == NULL ? VES_EUNAVAIL : VES_EINDEX;
}

static int check_tether_command(int w) {
  if (t_limits == NULL) return VES_EUNAVAIL;
  if (w < 0 || w >= t_limits->nw) return VES_EINDEX;
  return VES_OK;
}

/* Appends a command; returns it, or NULL when out of memory (the tick is then not sent). */
static ves_idl_Command* append(ves_idl_CommandKind kind, int w, double a0, double a1, double a2) {
  struct cfa_answer* a = t_answer;
  ves_idl_Command* c;
  if (a->actuators.commands._length == a->capacity) {
    const uint32_t grown = a->capacity > 0 ? 2 * a->capacity : 64;
    ves_idl_Command* commands = realloc(a->commands, grown * sizeof *commands);
    char** texts;
    if (commands == NULL) {
      t_out_of_memory = 1;
      return NULL;
    }
    a->commands = commands;
    texts = realloc(a->texts, grown * sizeof *texts);
    if (texts == NULL) {
      t_out_of_memory = 1;
      return NULL;
    }
    memset(texts + a->capacity, 0, (grown - a->capacity) * sizeof *texts);
    a->texts = texts;
    a->capacity = grown;
  }
  c = &a->commands[a->actuators.commands._length++];
  c->kind = kind;
  c->tether = w;
  c->arg0 = a0;
  c->arg1 = a1;
  c->arg2 = a2;
  c->text = (char*)"";
  return c;
}

static int direction_out(const ves_idl_Vector3* v, int code, double* ux, double* uy, double* uz) {
  if (ux == NULL || uy == NULL || uz == NULL) return VES_EINVAL;
  *ux = v != NULL ? v->x : NAN;
  *uy = v != NULL ? v->y : NAN;
  *uz = v != NULL ? v->z : NAN;
  return code;
}

/* The sim's sign of a cut main tether: tether0_cut for tether 0, a zero root direction. */
static int main_tether_cut(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  if (t == NULL) return 0;
  if (w == 0 && t_sensors->tether0_cut) return 1;
  return t->root_direction.x == 0.0 && t->root_direction.y == 0.0 && t->root_direction.z == 0.0;
}

static int check_reel_command(ves_idl_CommandKind kind, int w, double a0, double t, int available) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (!available) return VES_EUNAVAIL;
  if (!isfinite(a0) || !isfinite(t)) return VES_EINVAL;
  if ((kind == ves_idl_CMD_REEL_SPEED || kind == ves_idl_CMD_CHANGE_TETHER_LENGTH) &&
      main_tether_cut(w))
    return VES_EUNAVAIL;
  return VES_OK;
}

static int reel_speed_command(ves_idl_CommandKind kind, int w, double v, double t, int available) {
  const int check = check_reel_command(kind, w, v, t, available);
  double clamped;
  if (check != VES_OK) return check;
  clamped = clamp_to(v, t_limits->reel_minspeed_m_s, t_limits->reel_maxspeed_m_s);
  append(kind, w, v, t, 0.0); /* sent as requested; the sim applies the limit */
  return clamped != v ? VES_CLAMPED : VES_OK;
}

static int length_command(ves_idl_CommandKind kind, int w, double dL, double t, int available) {
  const int check = check_reel_command(kind, w, dL, t, available);
  int blocked;
  if (check != VES_OK) return check;
  blocked = (dL > 0 && !(t_limits->reel_maxspeed_m_s > 0)) ||
            (dL < 0 && !(t_limits->reel_minspeed_m_s < 0));
  append(kind, w, dL, t, 0.0);
  return blocked ? VES_CLAMPED : VES_OK;
}

/* ---- the tick ----------------------------------------------------------------------------- */

int cfa_run_tick(const ves_idl_Sensors* sensors, const ves_idl_HardwareLimits* limits, int init,
                 struct cfa_answer* answer) {
  memset(&answer->actuators, 0, sizeof answer->actuators);
  answer->actuators.run_id = sensors->run_id;
  answer->actuators.tick = sensors->tick;
  answer->actuators.time_s = sensors->time_s;
  t_sensors = sensors;
  t_limits = limits;
  t_answer = answer;
  t_out_of_memory = 0;
  if (init) flight_init();
  flight_step();
  t_sensors = NULL;
  t_limits = NULL;
  t_answer = NULL;
  answer->actuators.commands._buffer = answer->commands;
  answer->actuators.commands._maximum = answer->capacity;
  return t_out_of_memory ? -1 : 0;
}

void cfa_free(struct cfa_answer* answer) {
  uint32_t i;
  for (i = 0; i < answer->capacity; ++i) free(answer->texts[i]);
  free(answer->texts);
  free(answer->commands);
  memset(answer, 0, sizeof *answer);
}

/* ---- vesflight.h -------------------------------------------------------------------------- */

double get_time(void) {
  return t_sensors != NULL ? t_sensors->time_s : NAN;
}

double get_potdrop(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL ? t->potdrop_V : NAN;
}

double get_scpot(void) {
  return t_sensors != NULL ? t_sensors->scpot_V : NAN;
}

int get_tether_tip_direction(int w, double* ux, double* uy, double* uz) {
  const ves_idl_TetherSensors* t = tether(w);
  return direction_out(t != NULL ? &t->tip_direction : NULL, t != NULL ? VES_OK : tether_error(),
                       ux, uy, uz);
}

int get_tether_root_direction(int w, double* ux, double* uy, double* uz) {
  const ves_idl_TetherSensors* t = tether(w);
  return direction_out(t != NULL ? &t->root_direction : NULL, t != NULL ? VES_OK : tether_error(),
                       ux, uy, uz);
}

double get_tension(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL ? t->root_tension_N : NAN;
}

double get_plasma_density(void) {
  return t_sensors != NULL ? t_sensors->plasma_density_m3 : NAN;
}

int get_solar_wind(double* n, double* vx, double* vy, double* vz) {
  int code;
  if (n == NULL) return VES_EINVAL;
  code = direction_out(t_sensors != NULL ? &t_sensors->ion_velocity_m_s : NULL,
                       t_sensors != NULL ? VES_OK : VES_EUNAVAIL, vx, vy, vz);
  if (code == VES_EINVAL) return code;
  *n = t_sensors != NULL ? t_sensors->ion_density_m3 : NAN;
  return code;
}

double get_tether_remaining_length(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL ? t->remaining_length_m : NAN;
}

double get_extratether_remaining_length(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL && t_limits->extratethers ? t->extra_remaining_length_m : NAN;
}

double get_tether_outlet_length(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL ? t->outlet_length_m : NAN;
}

double get_extratether_outlet_length(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL && t_limits->extratethers ? t->extra_outlet_length_m : NAN;
}

double get_reel_command_timeremain(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  if (t == NULL) return NAN;
  return t->reel_mode == REEL_SPEED_CHANGE || t->reel_mode == REEL_LENGTH_CHANGE
             ? t->reel_command_timeremain_s
             : 0.0;
}

int set_gun_CV(double* I, double* V) {
  double voltage_V, max_current_A, current_A;
  if (t_limits == NULL) return VES_EUNAVAIL;
  if (I == NULL || V == NULL || !isfinite(*I) || !isfinite(*V)) return VES_EINVAL;
  voltage_V = clamp_to(*V, 0.0, t_limits->gun_maxvoltage_V);
  max_current_A = min_of(t_limits->gun_maxcurrent_A,
                         t_limits->gun_perveance_A_V1_5 * voltage_V * sqrt(voltage_V));
  if (voltage_V > 0) max_current_A = min_of(max_current_A, t_limits->gun_maxpower_W / voltage_V);
  current_A = clamp_to(*I, 0.0, max_of(0.0, max_current_A));
  t_answer->actuators.gun_set = true; /* the last call of the tick wins */
  t_answer->actuators.gun_current_A = current_A;
  t_answer->actuators.gun_voltage_V = voltage_V;
  {
    const int code = (current_A != *I || voltage_V != *V) ? VES_CLAMPED : VES_OK;
    *I = current_A;
    *V = voltage_V;
    return code;
  }
}

int set_resistance(int w, double* R) {
  const int check = check_tether_command(w);
  int code = VES_OK;
  double value;
  if (check != VES_OK) return check;
  if (R == NULL || !isfinite(*R)) return VES_EINVAL;
  value = *R;
  if (value > t_limits->max_resistance_Ohm) {
    code = VES_CLAMPED;
    value = t_limits->max_resistance_Ohm;
  } else if (value < 0) {
    code = VES_TOO_SMALL;
    value = 0;
  }
  append(ves_idl_CMD_RESISTANCE, w, value, 0.0, 0.0);
  *R = value;
  return code;
}

int set_reel_speed(int w, double v, double t) {
  return reel_speed_command(ves_idl_CMD_REEL_SPEED, w, v, t, 1);
}

int set_auxreel_speed(int w, double v, double t) {
  return reel_speed_command(ves_idl_CMD_AUX_REEL_SPEED, w, v, t,
                            t_limits != NULL && t_limits->auxtethers);
}

int set_extrareel_speed(int w, double v, double t) {
  return reel_speed_command(ves_idl_CMD_EXTRA_REEL_SPEED, w, v, t,
                            t_limits != NULL && t_limits->extratethers);
}

int change_tether_length(int w, double dL, double t) {
  return length_command(ves_idl_CMD_CHANGE_TETHER_LENGTH, w, dL, t, 1);
}

int change_extratether_length(int w, double dL, double t) {
  return length_command(ves_idl_CMD_CHANGE_EXTRATETHER_LENGTH, w, dL, t,
                        t_limits != NULL && t_limits->extratethers);
}

int set_thrust_scalar(int w, double F) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (!isfinite(F)) return VES_EINVAL;
  append(ves_idl_CMD_THRUST_SCALAR, w, F, 0.0, 0.0);
  return VES_OK;
}

int set_thrust_vector(int w, double Fx, double Fy, double Fz) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (!isfinite(Fx) || !isfinite(Fy) || !isfinite(Fz)) return VES_EINVAL;
  append(ves_idl_CMD_THRUST_VECTOR, w, Fx, Fy, Fz);
  return VES_OK;
}

int set_additional_force(double dFds) {
  if (t_limits == NULL) return VES_EUNAVAIL;
  if (!isfinite(dFds)) return VES_EINVAL;
  append(ves_idl_CMD_ADDITIONAL_FORCE, -1, dFds, 0.0, 0.0);
  return VES_OK;
}

int write_message(const char* msg) {
  size_t length = 0;
  ves_idl_Command* c;
  char** slot;
  if (t_limits == NULL) return VES_EUNAVAIL;
  if (msg == NULL) return VES_EINVAL;
  while (length <= MAX_MESSAGE_BYTES && msg[length] != '\0') ++length; /* bounded scan */
  c = append(ves_idl_CMD_WRITE_MESSAGE, -1, 0.0, 0.0, 0.0);
  if (c == NULL) return VES_OK; /* out of memory: the tick is not sent */
  if (length > MAX_MESSAGE_BYTES) length = MAX_MESSAGE_BYTES;
  slot = &t_answer->texts[t_answer->actuators.commands._length - 1];
  free(*slot);
  *slot = malloc(length + 1);
  if (*slot == NULL) {
    t_out_of_memory = 1;
    return VES_OK;
  }
  memcpy(*slot, msg, length);
  (*slot)[length] = '\0';
  c->text = *slot;
  return msg[length] != '\0' ? VES_CLAMPED : VES_OK;
}

int damping_mode_requested(void) {
  return t_sensors != NULL && t_sensors->damping_mode_requested ? 1 : 0;
}

int turning_mode_requested(void) {
  int mode;
  if (t_sensors == NULL) return 0;
  mode = t_sensors->turning_mode_requested;
  return mode >= -2 && mode <= 2 ? mode : 0;
}

int inclined_thrust_maximisation_mode_requested(void) {
  return t_sensors != NULL && t_sensors->inclined_thrust_maximisation_requested ? 1 : 0;
}

int tether0_cut(void) {
  return t_sensors != NULL && t_sensors->tether0_cut ? 1 : 0;
}

int ves_get_tether_count(void) {
  return t_limits != NULL ? (int)t_limits->nw : 0;
}

double ves_get_dt_flightalgo(void) {
  return t_limits != NULL ? t_limits->dt_flightalgo_s : NAN;
}

int ves_get_reel_mode(int w) {
  const ves_idl_TetherSensors* t = tether(w);
  return t != NULL ? (int)t->reel_mode : tether_error();
}

int ves_have_auxtethers(void) {
  return t_limits != NULL && t_limits->auxtethers ? 1 : 0;
}

int ves_have_extratethers(void) {
  return t_limits != NULL && t_limits->extratethers ? 1 : 0;
}
