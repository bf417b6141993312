/*
 * constant_voltage.c -- the trivial flight algorithm: full electron gun voltage, every
 * potentiometer shorted (all tethers at the spacecraft potential), nothing else.
 * It is the "uncontrolled" reference against which spin_control.c is compared.
 */
#include "vesflight.h"

#define CV_GUN_VOLTAGE_V 20e3 /* [V] requested gun voltage */
#define CV_GUN_CURRENT_A 0.05 /* [A] requested; the API clamps it to the power limit */

void flight_init(void) {
  double current_A = CV_GUN_CURRENT_A;
  double voltage_V = CV_GUN_VOLTAGE_V;
  int w;
  set_gun_CV(&current_A, &voltage_V);
  for (w = 0; w < ves_get_tether_count(); ++w) {
    double resistance_Ohm = 0.0;
    set_resistance(w, &resistance_Ohm);
  }
  write_message("constant_voltage: full voltage on every tether");
}

void flight_step(void) {
  static int cut_reported = 0;
  if (tether0_cut() && !cut_reported) {
    write_message("constant_voltage: tether 0 is cut");
    cut_reported = 1;
  }
}
