/*
 * state_hook_algorithm.c -- a test flight algorithm (a shared library for
 * tests/flight_node/algorithm_registry_test.cpp) with a state hook: a step counter, saved and
 * restored. Built twice: complete, and with VES_TEST_WITHOUT_RESTORE, exporting
 * flight_state_size() and flight_state_save() only (an incomplete hook the registry refuses).
 * With VES_TEST_API_VERSION it exports flight_api_version() returning that number; with
 * VES_TEST_WITHOUT_STEP it has no flight_step() (both refused unless the version is this one).
 * It calls no C API function, so a test program that does not export the API can load it.
 */
#include <string.h>

#include "vesflight.h"

static int steps; /* flight_step() calls since flight_init() */

void flight_init(void) {
  steps = 0;
}

#ifndef VES_TEST_WITHOUT_STEP
void flight_step(void) {
  ++steps;
}
#endif

#ifdef VES_TEST_API_VERSION
int flight_api_version(void) {
  return VES_TEST_API_VERSION;
}
#endif

size_t flight_state_size(void) {
  return sizeof steps;
}

int flight_state_save(void* buf, size_t size) {
  if (buf == NULL || size != sizeof steps) return -1;
  memcpy(buf, &steps, sizeof steps);
  return 0;
}

#ifndef VES_TEST_WITHOUT_RESTORE
int flight_state_restore(const void* buf, size_t size) {
  if (buf == NULL || size != sizeof steps) return -1;
  memcpy(&steps, buf, sizeof steps);
  return 0;
}
#endif
