/* A task that gives one callback of its all-or-none configured group: refused as a whole. */
#include <stddef.h>

#include "plugins/animat_plugin.h"

static double fitness(const animat_config* config, const animat_test_results* results) {
  (void)config, (void)results;
  return 0.0;
}

static void* configure(const animat_config* config) {
  (void)config;
  return NULL;
}

static animat_task_api kTask;
static const animat_plugin_descriptor kHoley = {ANIMAT_PLUGIN_ABI_VERSION,
                                                "holey",
                                                ANIMAT_PLUGIN_TASK,
                                                "a group given in part",
                                                NULL,
                                                NULL,
                                                NULL,
                                                &kTask};

int animat_plugin_register(animat_registrar* r) {
  kTask.fitness = fitness;
  kTask.configure = configure; /* without release and fitness_configured */
  return r->add(r, &kHoley);
}
