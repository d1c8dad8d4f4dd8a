/* A task whose descriptor, name, description, key list and callback table live on the stack of
 * its registration function, scrubbed once the host has taken them: the host must have copied
 * what it keeps (plugins/animat_plugin.h). */
#include <stddef.h>
#include <string.h>

#include "plugins/animat_plugin.h"

static double fitness(const void* configured, const animat_test_results* results) {
  (void)configured;
  return results->displacement;
}
static int configured;
static void* configure(const animat_config* config) {
  (void)config;
  return &configured;
}
static void release(void* self) {
  (void)self;
}

/* Through a volatile pointer, so that the compiler keeps the stores to objects about to die. */
static void* (*volatile scrub)(void*, int, size_t) = memset;

int animat_plugin_register(animat_registrar* r) {
  char name[] = "stacked";
  char description[] = "test 1's displacement, registered from the stack";
  char key[] = "fitness.t_max";
  const char* keys[] = {key, NULL};
  animat_task_api task;
  memset(&task, 0, sizeof task);
  task.food_tests = 0;
  task.configure = configure;
  task.release = release;
  task.fitness = fitness;
  animat_plugin_descriptor d = {
      ANIMAT_PLUGIN_ABI_VERSION, name, ANIMAT_PLUGIN_TASK, description, keys, NULL, NULL, &task};
  const int rc = r->add(r, &d);
  scrub(&task, 0xab, sizeof task);
  scrub(&d, 0xab, sizeof d);
  scrub(name, 0xab, sizeof name);
  scrub(description, 0xab, sizeof description);
  scrub(key, 0xab, sizeof key);
  scrub(keys, 0xab, sizeof keys);
  return rc;
}
