/*
 * echo_algorithm.c -- a test flight algorithm (loaded by flight_node with dlopen) whose
 * commands are a known function of the sensors, so tests/system/fake_sim.c can check every
 * command record, the clamping from HardwareLimits and the rejection of bad arguments.
 * Per tick: set_gun_CV(0.05 A, 50 kV) (clamped), set_resistance(0, 2e9) (clamped),
 * set_thrust_scalar(w, get_tension(w)) for every w, write_message("tick K").
 */
#include <math.h>
#include <stdio.h>

#include "vesflight.h"

static int echo_init_calls;

void flight_init(void) {
  ++echo_init_calls;
}

void flight_step(void) {
  char text[64];
  double current_A = 0.05, voltage_V = 50e3, resistance_Ohm = 2e9, ux, uy, uz;
  int w, bad = 0;
  const double k = get_time() / ves_get_dt_flightalgo();
  if (set_gun_CV(&current_A, &voltage_V) != VES_CLAMPED) bad = 1;
  if (set_resistance(0, &resistance_Ohm) != VES_CLAMPED) bad = 1;
  for (w = 0; w < ves_get_tether_count(); ++w) set_thrust_scalar(w, get_tension(w));
  /* Bad input: documented codes, nothing commanded. */
  if (get_tether_tip_direction(-1, &ux, &uy, &uz) != VES_EINDEX || !isnan(ux)) bad = 1;
  if (set_thrust_scalar(0, NAN) != VES_EINVAL) bad = 1;
  if (set_reel_speed(ves_get_tether_count(), 0.0, 0.0) != VES_EINDEX) bad = 1;
  if (!isnan(get_tension(1000))) bad = 1;
  if (echo_init_calls != 1) bad = 1;
  sprintf(text, bad ? "FAIL tick %.0f" : "tick %.0f", k);
  write_message(text);
}
