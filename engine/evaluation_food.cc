#include "engine/evaluation_food.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace animat {

FoodParticle place_food(const BodyState& s, const LocomotionResult& test1, int n,
                        const TestsParams& t, Rng& rng) {
  const double side = n < 2 ? 1.0 : -1.0;  // counter-clockwise from the axis is left
  const double angle =
      side * rng.uniform(t.food_angle_min_deg, t.food_angle_max_deg) * std::numbers::pi / 180.0;
  const double dist = rng.uniform(t.food_distance_min, t.food_distance_max);
  const double c = std::cos(angle), sn = std::sin(angle);
  const double dx = c * test1.heading_x - sn * test1.heading_y;
  const double dy = sn * test1.heading_x + c * test1.heading_y;
  return {s.x.mean() + dist * dx, s.y.mean() + dist * dy};
}

FoodTestResult run_food_test(BodySimulation& sim, const FoodParticle& food, const ModelParams& p,
                             bool stop_at_food) {
  sim.food = food;
  FoodTestResult r;
  const double touch = p.physics.cell_radius + p.tests.food_radius;
  const auto touching = [&] {
    const BodyState& s = sim.state();
    return (((s.x - food.x).square() + (s.y - food.y).square()) <= touch * touch).any();
  };
  int steps = 0;
  while (steps < p.tests.food_steps) {
    if (!r.reached && touching()) {
      r.reached = true;
      r.steps = steps;
    }
    if (r.reached && stop_at_food) break;
    if (!sim.step()) {
      // After the first touch the result is fixed; only a run measuring the skip gets here.
      if (!r.reached) r.instability = sim.instability();
      break;
    }
    ++steps;
  }
  r.simulated = steps;
  if (!r.reached) {
    r.steps = steps;
    if (!r.instability && touching()) r.reached = true;
  }
  const BodyState& s = sim.state();
  const double nearest = ((s.x - food.x).square() + (s.y - food.y).square()).minCoeff();
  r.remaining = r.reached ? 0.0 : std::max(0.0, std::sqrt(nearest) - touch);
  sim.food.reset();
  return r;
}

}  // namespace animat
