#include "engine/evaluation/evaluation_food_tests.h"

#include <algorithm>
#include <vector>

#include "engine/body/body_lanes.h"

namespace animat {
namespace {

// One food test on a lane, step by step as run_food_test runs it on a simulation.
struct LaneTest {
  FoodParticle food;
  FoodTestResult r;
  int steps = 0;
  bool done = false;

  // Before a step: whether the test ends here (the particle touched, or the steps used up).
  bool ends_before_step(const BodySimulation& sim, const ModelParams& p) {
    if (steps >= p.tests.food_steps) return true;
    if (!r.reached && touches_food(sim.state(), food, p)) {
      r.reached = true;
      r.steps = steps;
    }
    return r.reached && p.skips.stop_at_food;
  }
  // After a step: whether the guard ended it.
  bool ends_after_step(const BodySimulation& sim) {
    if (sim.instability()) {
      if (!r.reached) r.instability = sim.instability();
      return true;
    }
    ++steps;
    return false;
  }
  void finish(const BodySimulation& sim, const ModelParams& p) {
    r.simulated = steps;
    if (!r.reached) {
      r.steps = steps;
      if (!r.instability && touches_food(sim.state(), food, p)) r.reached = true;
    }
    r.remaining = r.reached ? 0.0 : centre_of_mass_distance(sim.state(), food);
    done = true;
  }
};

// Tests [first, first + count) of placed, the clear ones as lanes of one batch; false once
// hooks.finish asked to stop.
bool run_group(BodySimulation& sim, const SimulationSnapshot& start,
               std::span<const FoodPlacement> placed, int first, int count, const ModelParams& p,
               const FoodTestHooks& hooks) {
  std::vector<int> test_of_lane;
  for (int n = first; n < first + count; ++n)
    if (placed[n].clear) test_of_lane.push_back(n);
  const int lanes = static_cast<int>(test_of_lane.size());
  BatchedSimulations batch = lanes > 0 ? BatchedSimulations::of(sim, lanes) : BatchedSimulations{};
  std::vector<LaneTest> tests(lanes);
  for (int i = 0; i < lanes; ++i) {
    BodySimulation& lane = batch.lanes[i];
    lane.restore(start);
    lane.food = tests[i].food = placed[test_of_lane[i]].food;
    if (hooks.after_step) lane.on_step = hooks.after_step;
    if (hooks.begin) hooks.begin(test_of_lane[i], lane);
  }
  for (int live = lanes; live > 0;) {
    for (int i = 0; i < lanes; ++i) {
      if (tests[i].done || !tests[i].ends_before_step(batch.lanes[i], p)) continue;
      tests[i].finish(batch.lanes[i], p);
      batch.retire(i);
      --live;
    }
    if (live == 0) break;
    batch.step();
    for (int i = 0; i < lanes; ++i) {
      if (tests[i].done || !tests[i].ends_after_step(batch.lanes[i])) continue;
      tests[i].finish(batch.lanes[i], p);
      batch.retire(i);
      --live;
    }
  }
  for (int n = first, i = 0; n < first + count; ++n) {
    if (placed[n].clear) {
      if (!hooks.finish(n, batch.lanes[i], tests[i].r)) return false;
      ++i;
      continue;
    }
    sim.restore(start);
    if (hooks.begin) hooks.begin(n, sim);
    if (!hooks.finish(n, sim, unplaceable_food_test(sim.state(), placed[n].food, p))) return false;
  }
  return true;
}

}  // namespace

void run_food_tests(BodySimulation& sim, const SimulationSnapshot& start,
                    std::span<const FoodPlacement> placed, const ModelParams& p, int width,
                    const FoodTestHooks& hooks) {
  const int tests = static_cast<int>(placed.size());
  if (hooks.begin || hooks.after_step) width = 1;
  if (!sim.backend().batches()) {  // one after another on the simulation itself
    for (int n = 0; n < tests; ++n) {
      sim.restore(start);
      if (hooks.begin) hooks.begin(n, sim);
      const FoodTestResult r = placed[n].clear
                                   ? run_food_test(sim, placed[n].food, p, p.skips.stop_at_food)
                                   : unplaceable_food_test(sim.state(), placed[n].food, p);
      if (!hooks.finish(n, sim, r)) return;
    }
    return;
  }
  width = std::max(width, 1);
  for (int first = 0; first < tests; first += width)
    if (!run_group(sim, start, placed, first, std::min(width, tests - first), p, hooks)) return;
}

}  // namespace animat
