// Plugins "chemotaxis" and "locomotion" (tasks): the paper's fitness of Eq. 1 over test 1 and
// four food tests, and test 1 alone (d / c_m).
#include "engine/components.h"
#include "plugins/plugin_export.h"

namespace animat {
namespace {

double fitness(const animat_config* c, const animat_test_results* r, int food_tests) {
  Evaluation ev;
  ev.displacement = r->displacement;
  for (int n = 0; n < food_tests && n < r->num_food_tests; ++n) {
    ev.remaining[n] = r->remaining[n];
    ev.food_steps[n] = r->steps[n];
  }
  return chemotaxis_fitness(ev, experiment_from_config(c).model.fitness, food_tests);
}

const char* const kKeys[] = {"fitness.c_m", "fitness.c_f", "fitness.t_max", "fitness.s_r", nullptr};

const animat_task_api kChemotaxisApi{kNumFoodTests,
                                     [](const animat_config* c, const animat_test_results* r) {
                                       return fitness(c, r, kNumFoodTests);
                                     }};
const animat_task_api kLocomotionApi{
    0, [](const animat_config* c, const animat_test_results* r) { return fitness(c, r, 0); }};

const animat_plugin_descriptor kChemotaxis{
    ANIMAT_PLUGIN_ABI_VERSION,
    "chemotaxis",
    ANIMAT_PLUGIN_TASK,
    "test 1 and four food tests; f = d/c_m + sum (1 - d_n/c_f + s_r (1 - t_n/t_max)) [paper]",
    kKeys,
    nullptr,
    nullptr,
    &kChemotaxisApi};
const animat_plugin_descriptor kLocomotion{ANIMAT_PLUGIN_ABI_VERSION,
                                           "locomotion",
                                           ANIMAT_PLUGIN_TASK,
                                           "test 1 only; f = d / c_m",
                                           kKeys,
                                           nullptr,
                                           nullptr,
                                           &kLocomotionApi};

}  // namespace
}  // namespace animat

extern "C" int animat_plugin_register(animat_registrar* r) {
  if (const int rc = r->add(r, &animat::kChemotaxis)) return rc;
  return r->add(r, &animat::kLocomotion);
}
