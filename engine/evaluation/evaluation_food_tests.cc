#include "engine/evaluation/evaluation_food_tests.h"

#include <algorithm>
#include <memory>
#include <vector>

namespace animat {
namespace {

// Tests [first, first + count) of placed, the clear ones as the lanes of one world; false once
// hooks.finish asked to stop.
bool run_group(BodySimulation& sim, const SimulationSnapshot& start,
               std::span<const FoodPlacement> placed, int first, int count, const ModelParams& p,
               const FoodTestHooks& hooks) {
  std::vector<int> test_of_lane;
  for (int n = first; n < first + count; ++n)
    if (placed[n].clear) test_of_lane.push_back(n);
  const int lanes = static_cast<int>(test_of_lane.size());
  const std::unique_ptr<PhysicsBackend> world = sim.world().new_world();
  std::vector<BodySimulation> sims;
  std::vector<FoodTest> tests(lanes, FoodTest(p.skips.stop_at_food));
  if (lanes > 0) world->set_scene(sim.scene(), start.state, lanes);
  sims.reserve(lanes);
  for (int i = 0; i < lanes; ++i) {
    BodySimulation& lane = sims.emplace_back(sim, *world, i);
    lane.restore(start);
    lane.food = placed[test_of_lane[i]].food;
    if (hooks.after_step) lane.on_step = hooks.after_step;
    if (hooks.begin) hooks.begin(test_of_lane[i], lane);
  }
  const auto finish = [&](int i) {
    tests[i].finish(sims[i], p);
    world->retire(i);
  };
  for (int live = lanes; live > 0;) {
    for (int i = 0; i < lanes; ++i) {
      if (tests[i].done || !tests[i].ends_before_step(sims[i], p)) continue;
      finish(i);
      --live;
    }
    if (live == 0) break;
    // A lane its guard stopped ends after its step (ends_after_step), so every live lane
    // begins its step here.
    for (int i = 0; i < lanes; ++i)
      if (!tests[i].done) sims[i].begin_step();
    world->step();
    for (int i = 0; i < lanes; ++i) {
      if (tests[i].done) continue;
      sims[i].end_step();
      if (!tests[i].ends_after_step(sims[i])) continue;
      finish(i);
      --live;
    }
  }
  for (int n = first, i = 0; n < first + count; ++n) {
    if (placed[n].clear) {
      if (!hooks.finish(n, sims[i], tests[i].r)) return false;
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
  width = std::max(width, 1);
  for (int first = 0; first < tests; first += width)
    if (!run_group(sim, start, placed, first, std::min(width, tests - first), p, hooks)) return;
}

}  // namespace animat
