#include "engine/evaluation/evaluator.h"

#include <algorithm>
#include <array>

#include <fmt/format.h>

#include "engine/evaluation/body_shape.h"
#include "engine/evaluation/evaluation_food_tests.h"
#include "engine/evaluation/evaluation_locomotion.h"
#include "genome/grn_viability.h"

namespace animat {
namespace {

constexpr const char* kNoActuation = "(iii) expansion and contraction never vary";

}  // namespace

Evaluation evaluate(const Genome& genome, const Experiment& e, const Components& c,
                    std::uint64_t seed, EvaluationObserver* observer) {
  return evaluate(genome, e, *c.parts(e), seed, observer);
}

Evaluation evaluate(const Genome& genome, const Experiment& e, const Parts& parts,
                    std::uint64_t seed, EvaluationObserver* observer) {
  const ModelParams& p = e.model;
  Evaluation ev;
  // A failed viability check ends the evaluation unless skips.viability_early_out is off;
  // then the rest still runs (to measure the saving) and the individual stays non-viable.
  const auto failed = [&](std::string why) {
    if (ev.reason.empty()) ev.reason = std::move(why);
    return e.model.skips.viability_early_out;
  };
  bool failed_before_development = false;  // then an early-out run never knew the cell count
  const auto result = [&]() {
    if (failed_before_development) ev.cells = 0;
    if (ev.reason.empty()) {
      ev.viable = true;
      ev.fitness = 0.0;
    } else {  // what a non-viable individual keeps, however far it was simulated
      ev.displacement = 0.0;
      ev.remaining = {};
      ev.food_steps = {};
    }
    return ev;
  };
  // (i) is a property of the genome's network: a prescribed controller reads no genome.
  if (e.scene.controller == "grn" && !has_input_output_paths(decode(genome, p.grn)) &&
      failed("(i) no path from an input to the division and actuation outputs"))
    return result();
  failed_before_development = !ev.reason.empty();
  const TaskRules& task = parts.task();
  BodySimulation sim(p, parts.backend(), parts.controller(genome));
  const bool grows = e.scene.start == SceneStart::kZygote;
  if (grows)
    sim.start_zygote();
  else
    sim.start_adult(scene_body(e));  // a given adult body: no development, no (ii)
  // The observer's view: each phase opened at its first state and closed with its outcome.
  const auto begin = [&](std::string_view name, const FoodParticle* food) {
    if (observer) observer->begin_phase(name, sim, food);
  };
  const auto end = [&](std::string_view summary) {
    if (observer) observer->end_phase(sim, summary);
  };
  if (observer) sim.on_step = [observer](const BodySimulation& s) { observer->after_step(s); };
  if (grows) begin("development", nullptr);
  const bool developed = !grows || sim.develop();
  ev.simulated_steps = sim.steps_done();
  ev.cells = sim.num_cells();
  const BodyShape shape = body_shape(sim.state(), sim.scene().num_chambers());
  ev.chambers = shape.chambers;
  ev.line = shape.kind == ShapeClass::kLine;
  if (!developed) {
    failed("unstable in development: " + sim.instability()->describe());
    end(ev.reason);
    return result();
  }
  if (grows)
    end(fmt::format("{} cells, last division at step {}", ev.cells, sim.last_division_step()));
  if (ev.cells < p.tests.min_cells &&
      failed(fmt::format("{} cells, fewer than tests.min_cells", ev.cells)))
    return result();
  if (grows && !development_settled(sim, p) &&
      failed(fmt::format("(ii) division at step {}", sim.last_division_step())))
    return result();
  // (iii) before the physics of test 1 when early-outs are on: the same verdict, and a body
  // that never actuates costs controller steps only.
  if (e.model.skips.viability_early_out && e.model.skips.actuation_precheck &&
      !outputs_vary_in_locomotion_test(sim, p) && failed(kNoActuation))
    return result();
  begin("test 1", nullptr);
  const LocomotionResult test1 = run_locomotion_test(sim, p);
  ev.simulated_steps += p.tests.locomotion_steps;
  if (test1.instability) {
    failed("unstable in test 1: " + test1.instability->describe());
    end(ev.reason);
    return result();
  }
  end(fmt::format("displacement {:.4g} u", test1.displacement));
  if (!test1.outputs_vary && failed(kNoActuation)) return result();
  ev.displacement = test1.displacement;
  if (task.food_tests > 0) {
    sim.perturb(p.perturbation);  // the food tests' body and senses
    const SimulationSnapshot end_of_test1 = sim.snapshot();
    const int tests = std::min(task.food_tests, kNumFoodTests);
    std::array<FoodPlacement, kNumFoodTests> placed;
    for (int n = 0; n < tests; ++n) {
      Rng rng(derive_seed(seed, {static_cast<std::uint64_t>(n)}));
      placed[n] = place_food(end_of_test1.state, test1, n, p, rng);
    }
    bool stopped = false;
    FoodTestHooks hooks;
    if (observer) {
      hooks.begin = [&](int n, const BodySimulation& at) {
        observer->begin_phase(fmt::format("test {}", n + 2), at, &placed[n].food);
      };
      hooks.after_step = [observer](const BodySimulation& s) { observer->after_step(s); };
    }
    hooks.finish = [&](int n, const BodySimulation& at, const FoodTestResult& r) {
      const auto close = [&](std::string_view summary) {
        if (observer) observer->end_phase(at, summary);
      };
      ev.simulated_steps += r.simulated;
      if (r.instability) {
        failed(fmt::format("unstable in test {}: {}", n + 2, r.instability->describe()));
        close(ev.reason);
        stopped = true;
        return false;
      }
      if (!placed[n].clear)
        close(fmt::format("every placement touched the body: not reached, {:.4g} u", r.remaining));
      else
        close(r.reached
                  ? fmt::format("reached food after {} steps", r.steps)
                  : fmt::format("food not reached in {} steps, {:.4g} u from the centre of mass",
                                r.steps, r.remaining));
      ev.remaining[n] = r.remaining;
      ev.food_steps[n] = r.steps;
      return true;
    };
    run_food_tests(sim, end_of_test1, std::span(placed.data(), tests), p, p.physics.batch_lanes,
                   hooks);
    if (stopped) return result();
  }
  const bool viable = ev.reason.empty();
  result();
  if (viable) ev.fitness = task.fitness(ev);
  return ev;
}

}  // namespace animat
