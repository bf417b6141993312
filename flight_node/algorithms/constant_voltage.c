/*
 * constant_voltage.c -- the trivial flight algorithm: full electron gun voltage, every
 * potentiometer shorted (all tethers at the spacecraft potential), nothing else.
 * It is the "uncontrolled" reference against which spin_control.c is compared.
 * Its only state (whether the tether-0 cut was reported) is saved by the state hook below.
 */
#include <string.h>

#include "vesflight.h"

#define CV_GUN_VOLTAGE_V 20e3 /* [V] requested gun voltage */
#define CV_GUN_CURRENT_A 0.05 /* [A] requested; the API clamps it to the power limit */

/* State layout (native byte order): magic, version (unsigned int each), cut_reported (int). */
#define CV_STATE_MAGIC 0x43565354u /* "CVST" */
#define CV_STATE_VERSION 1u
#define CV_STATE_BYTES (2 * sizeof(unsigned int) + sizeof(int))

static int cv_cut_reported; /* "tether 0 is cut" was written in this run */

void flight_init(void) {
  double current_A = CV_GUN_CURRENT_A;
  double voltage_V = CV_GUN_VOLTAGE_V;
  int w;
  set_gun_CV(&current_A, &voltage_V);
  for (w = 0; w < ves_get_tether_count(); ++w) {
    double resistance_Ohm = 0.0;
    set_resistance(w, &resistance_Ohm);
  }
  cv_cut_reported = 0;
  write_message("constant_voltage: full voltage on every tether");
}

void flight_step(void) {
  if (tether0_cut() && !cv_cut_reported) {
    write_message("constant_voltage: tether 0 is cut");
    cv_cut_reported = 1;
  }
}

size_t flight_state_size(void) {
  return CV_STATE_BYTES;
}

int flight_state_save(void* buf, size_t size) {
  const unsigned int header[2] = {CV_STATE_MAGIC, CV_STATE_VERSION};
  if (buf == NULL || size != CV_STATE_BYTES) return -1;
  memcpy(buf, header, sizeof header);
  memcpy((unsigned char*)buf + sizeof header, &cv_cut_reported, sizeof cv_cut_reported);
  return 0;
}

int flight_state_restore(const void* buf, size_t size) {
  unsigned int header[2];
  int cut_reported;
  if (buf == NULL || size != CV_STATE_BYTES) return -1;
  memcpy(header, buf, sizeof header);
  if (header[0] != CV_STATE_MAGIC || header[1] != CV_STATE_VERSION) return -2;
  memcpy(&cut_reported, (const unsigned char*)buf + sizeof header, sizeof cut_reported);
  if (cut_reported != 0 && cut_reported != 1) return -3;
  cv_cut_reported = cut_reported;
  return 0;
}
