/*
 * request_echo_algorithm.c -- a test flight algorithm (a shared library for sim_node --algorithm
 * and flight_node --algorithm) that echoes the user requests and the tether-0 cut into a
 * command the time series records: every tick it sets the potentiometer of tether 1 to
 *   R = 1e6 Ohm * (1 + damping + 2 inclined_thrust + 4 tether0_cut + 8 (turning + 2)),
 * so sim_node_system.sh cut_tether can read back, from the CSV column potentiometer[1], what the
 * algorithm saw (over DDS in lock-step, in-process in a free run).
 */
#include "vesflight.h"

void flight_init(void) {}

void flight_step(void) {
  const int code = damping_mode_requested() + 2 * inclined_thrust_maximisation_mode_requested() +
                   4 * tether0_cut() + 8 * (turning_mode_requested() + 2);
  double resistance_Ohm = 1e6 * (1.0 + code); /* at most 40 MOhm: below max_resistance */
  if (ves_get_tether_count() > 1) set_resistance(1, &resistance_Ohm);
}
