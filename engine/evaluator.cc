#include "engine/evaluator.h"

#include <algorithm>

#include <fmt/format.h>

#include "engine/evaluation_locomotion.h"
#include "genome/grn_viability.h"

namespace animat {

Evaluation evaluate(const Genome& genome, const Experiment& e, const Components& c,
                    std::uint64_t seed) {
  const ModelParams& p = e.model;
  Evaluation ev;
  const Network net = decode(genome, p.grn);
  if (!has_input_output_paths(net)) {
    ev.reason = "(i) no path from an input to the division and actuation outputs";
    return ev;
  }
  const TaskRules task = c.task(e.task, e);
  BodySimulation sim(p, c.backend(e.backend, e), c.controller(e.scene.controller, e, genome));
  sim.start_zygote();
  const bool developed = sim.develop();
  ev.simulated_steps = sim.steps_done();
  ev.cells = sim.num_cells();
  if (!developed) {
    ev.reason = "unstable in development: " + sim.instability()->describe();
    return ev;
  }
  if (ev.cells < p.tests.min_cells) {
    ev.reason = fmt::format("{} cells, fewer than tests.min_cells", ev.cells);
    return ev;
  }
  if (!development_settled(sim, p)) {
    ev.reason = fmt::format("(ii) division at step {}", sim.last_division_step());
    return ev;
  }
  const LocomotionResult test1 = run_locomotion_test(sim, p);
  ev.simulated_steps += p.tests.locomotion_steps;
  if (test1.instability) {
    ev.reason = "unstable in test 1: " + test1.instability->describe();
    return ev;
  }
  if (!test1.outputs_vary) {
    ev.reason = "(iii) expansion and contraction never vary";
    return ev;
  }
  ev.displacement = test1.displacement;
  if (task.food_tests > 0) {
    const SimulationSnapshot end_of_test1 = sim.snapshot();
    for (int n = 0; n < std::min(task.food_tests, kNumFoodTests); ++n) {
      Rng rng(derive_seed(seed, {static_cast<std::uint64_t>(n)}));
      const FoodParticle food = place_food(end_of_test1.state, test1, n, p.tests, rng);
      const FoodTestResult r = run_food_test(sim, end_of_test1, food, p);
      ev.simulated_steps += r.steps;
      if (r.instability) {
        ev.reason = fmt::format("unstable in test {}: {}", n + 2, r.instability->describe());
        return ev;
      }
      ev.remaining[n] = r.remaining;
      ev.food_steps[n] = r.steps;
    }
  }
  ev.viable = true;
  ev.fitness = task.fitness(ev);
  return ev;
}

}  // namespace animat
