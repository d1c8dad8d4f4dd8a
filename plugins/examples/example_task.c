/* An out-of-tree plugin, built against plugins/animat_plugin.h alone: the task "distance",
 * test 1 only, whose fitness is the displacement in u. Build it anywhere with
 *   cc -shared -fPIC -I<dir of animat_plugin.h> example_task.c -o example_task.so
 * and put the .so in a plugin directory (ANIMAT_PLUGIN_PATH or an experiment's plugin_dirs). */
#include "animat_plugin.h"

/* It reads no key: what configure makes is a placeholder. */
static int configured;
static void* configure(const animat_config* config) {
  (void)config;
  return &configured;
}
static void release(void* self) {
  (void)self;
}
static double distance_fitness(const void* self, const animat_test_results* r) {
  (void)self;
  return r->displacement;
}

static const animat_task_api kApi = {
    .food_tests = 0, .configure = configure, .release = release, .fitness = distance_fitness};
static const char* const kKeys[] = {NULL};
static const animat_plugin_descriptor kDistance = {
    .abi_version = ANIMAT_PLUGIN_ABI_VERSION,
    .name = "distance",
    .kind = ANIMAT_PLUGIN_TASK,
    .description = "example: test 1 only, fitness = displacement in u",
    .config_keys = kKeys,
    .task = &kApi};

int animat_plugin_register(animat_registrar* r) {
  return r->add(r, &kDistance);
}
