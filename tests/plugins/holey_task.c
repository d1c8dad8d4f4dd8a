/* A task with a fitness but neither configure nor release: refused when it registers. */
#include <stddef.h>

#include "plugins/animat_plugin.h"

static double fitness(const void* configured, const animat_test_results* results) {
  (void)configured, (void)results;
  return 0.0;
}

static animat_task_api kTask;
static const animat_plugin_descriptor kHoley = {ANIMAT_PLUGIN_ABI_VERSION,
                                                "holey",
                                                ANIMAT_PLUGIN_TASK,
                                                "callbacks left out",
                                                NULL,
                                                NULL,
                                                NULL,
                                                &kTask};

int animat_plugin_register(animat_registrar* r) {
  kTask.fitness = fitness;
  return r->add(r, &kHoley);
}
