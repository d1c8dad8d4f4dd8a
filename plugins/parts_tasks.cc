// Tasks "chemotaxis" (test 1 and the food tests, the paper's Eq. 1) and "locomotion" (test 1
// alone, d / c_m).
#include "engine/evaluation/fitness.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

TaskRules chemotaxis(const Experiment& e) {
  const FitnessParams f = e.model.fitness;
  return {kNumFoodTests,
          [f](const Evaluation& ev) { return chemotaxis_fitness(ev, f, kNumFoodTests); }};
}

TaskRules locomotion(const Experiment& e) {
  const FitnessParams f = e.model.fitness;
  return {0, [f](const Evaluation& ev) { return chemotaxis_fitness(ev, f, 0); }};
}

const char* const kKeys[] = {"fitness.*", nullptr};

const FirstPartyPart kParts[] = {
    {"chemotaxis", ANIMAT_PLUGIN_TASK,
     "test 1 and four food tests; f = d/c_m + sum (1 - d_n/c_f + s_r (1 - t_n/t_max)) [paper]",
     kKeys, nullptr, nullptr, &chemotaxis},
    {"locomotion", ANIMAT_PLUGIN_TASK, "test 1 only; f = d / c_m", kKeys, nullptr, nullptr,
     &locomotion}};

}  // namespace

std::span<const FirstPartyPart> task_parts() {
  return kParts;
}

}  // namespace animat
