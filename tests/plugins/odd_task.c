/* A task that asks for 99 food tests (the header allows 0 to 4): refused when it registers. */
#include <stddef.h>

#include "plugins/animat_plugin.h"

static double fitness(const void* config, const animat_test_results* results) {
  (void)config, (void)results;
  return 0.0;
}

static animat_task_api kTask;
static const animat_plugin_descriptor kOdd = {ANIMAT_PLUGIN_ABI_VERSION,
                                              "odd",
                                              ANIMAT_PLUGIN_TASK,
                                              "too many food tests",
                                              NULL,
                                              NULL,
                                              NULL,
                                              &kTask};

int animat_plugin_register(animat_registrar* r) {
  kTask.food_tests = 99;
  kTask.fitness = fitness;
  return r->add(r, &kOdd);
}
