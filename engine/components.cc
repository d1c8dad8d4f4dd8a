#include "engine/components.h"

#include <fmt/format.h>

#include "engine/controller_waveform_cells.h"
#include "engine/experiment_scene.h"
#include "genome/input_error.h"

namespace animat {

double chemotaxis_fitness(const Evaluation& e, const FitnessParams& f, int food_tests) {
  double sum = e.displacement / f.c_m;
  for (int n = 0; n < food_tests; ++n)
    sum += 1.0 - e.remaining[n] / f.c_f + f.s_r * (1.0 - e.food_steps[n] / f.t_max);
  return sum;
}

std::unique_ptr<PhysicsBackend> BuiltinComponents::backend(std::string_view name,
                                                           const Experiment& e) const {
  return make_(name, e.model.physics);
}

std::unique_ptr<CellController> BuiltinComponents::controller(std::string_view name,
                                                              const Experiment& e,
                                                              const Genome& genome) const {
  if (name == "grn")
    return make_grn_controller(decode(genome, e.model.grn, e.skips.prune_grn), e.model);
  if (name == "waveform")
    return std::make_unique<WaveformController>(e.scene.waveform, e.model.development.max_cells);
  throw InputError(fmt::format("controller: unknown controller '{}' (known: grn, waveform)", name));
}

TaskRules BuiltinComponents::task(std::string_view name, const Experiment& e) const {
  const FitnessParams f = e.model.fitness;
  if (name == "chemotaxis")
    return {kNumFoodTests, [f](const Evaluation& ev) { return chemotaxis_fitness(ev, f, 4); }};
  if (name == "locomotion")
    return {0, [f](const Evaluation& ev) { return chemotaxis_fitness(ev, f, 0); }};
  throw InputError(fmt::format("task: unknown task '{}' (known: chemotaxis, locomotion)", name));
}

}  // namespace animat
