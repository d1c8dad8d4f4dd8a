/* A plugin built for another ABI version: the loader must refuse it. */
#include "plugins/animat_plugin.h"

static double zero(const void* c, const animat_test_results* r) {
  (void)c;
  (void)r;
  return 0.0;
}
static const animat_task_api kApi = {0, NULL, NULL, zero};
static const animat_plugin_descriptor kFuture = {ANIMAT_PLUGIN_ABI_VERSION + 1,
                                                 "future",
                                                 ANIMAT_PLUGIN_TASK,
                                                 "from the future",
                                                 NULL,
                                                 NULL,
                                                 NULL,
                                                 &kApi};

int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &kFuture);
}
