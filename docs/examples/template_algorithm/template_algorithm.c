/*
 * template_algorithm.c -- the smallest useful vesvision flight algorithm, to copy and start from
 * (docs/flight_api.md, "Build your own algorithm").
 *
 * What it does: at the start of a run it puts the electron gun at full voltage (the API clamps
 * the request to the hardware limits and tells what was set) and shorts every potentiometer
 * (every tether at the spacecraft potential, full thrust); then, once per simulated hour, it
 * reports the mean root tension of the tethers through write_message (shown by the viewers).
 * It keeps one piece of state between steps (the time of the next report), so it also has the
 * optional state hook: a checkpointed run restores it exactly.
 *
 * Build (against the installed SDK):
 *   cmake -S . -B build -DCMAKE_PREFIX_PATH=<prefix> && cmake --build build
 *   or: cc -shared -fPIC template_algorithm.c $(pkg-config --cflags --libs vesflight) \
 *         -o libtemplate_algorithm.so
 * Run:
 *   sim_node --pacing free --algorithm ./libtemplate_algorithm.so ...        (in-process)
 *   flight_node --algorithm ./libtemplate_algorithm.so  + sim_node --pacing lockstep
 */
#include <stdio.h>
#include <string.h>

#include "vesflight.h"

#define REPORT_PERIOD_S 3600.0 /* [s] simulated time between two reports */

static double next_report_s; /* the state: sim time of the next report [s] */

/* Lets flight_node refuse this library if it was built against another vesflight.h. */
int flight_api_version(void) {
  return VES_FLIGHT_API_VERSION;
}

void flight_init(void) {
  double current_A = 1.0; /* more than any gun gives: the API sets the most it allows */
  double voltage_V = 1e6; /* [V] likewise: clamped to gun_maxvoltage */
  char text[128];
  int w;
  set_gun_CV(&current_A, &voltage_V); /* current_A, voltage_V now hold what was set */
  for (w = 0; w < ves_get_tether_count(); ++w) {
    double resistance_Ohm = 0.0;
    set_resistance(w, &resistance_Ohm);
  }
  snprintf(text, sizeof text, "template: gun at %.0f V, %.4f A", voltage_V, current_A);
  write_message(text);
  next_report_s = get_time() + REPORT_PERIOD_S;
}

void flight_step(void) {
  const int n = ves_get_tether_count();
  double sum_N = 0.0;
  char text[128];
  int w;
  if (get_time() < next_report_s) return;
  for (w = 0; w < n; ++w) sum_N += get_tension(w);
  snprintf(text, sizeof text, "template: t = %.0f s, mean root tension %.4f N", get_time(),
           n > 0 ? sum_N / n : 0.0);
  write_message(text);
  next_report_s += REPORT_PERIOD_S;
}

/* The state hook: the bytes of next_report_s behind a magic number, so that restore recognises
 * its own state (another algorithm's bytes are refused). */
#define TEMPLATE_STATE_MAGIC 0x544d504cu /* "TMPL" */

size_t flight_state_size(void) {
  return sizeof(unsigned int) + sizeof next_report_s;
}

int flight_state_save(void* buf, size_t size) {
  const unsigned int magic = TEMPLATE_STATE_MAGIC;
  if (buf == NULL || size != flight_state_size()) return -1;
  memcpy(buf, &magic, sizeof magic);
  memcpy((unsigned char*)buf + sizeof magic, &next_report_s, sizeof next_report_s);
  return 0;
}

int flight_state_restore(const void* buf, size_t size) {
  unsigned int magic;
  if (buf == NULL || size != flight_state_size()) return -1;
  memcpy(&magic, buf, sizeof magic);
  if (magic != TEMPLATE_STATE_MAGIC) return -2;
  memcpy(&next_report_s, (const unsigned char*)buf + sizeof magic, sizeof next_report_s);
  return 0;
}
