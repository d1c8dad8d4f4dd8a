#include "engine/evaluation/evaluation_food.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/model/ordered_sum.h"

namespace animat {

double centre_of_mass_distance(const StateView& s, const FoodParticle& food) {
  return std::hypot(ordered_mean(s.x) - food.x, ordered_mean(s.y) - food.y);
}

bool touches_food(const StateView& s, const FoodParticle& food, const ModelParams& p) {
  const double touch = p.physics.cell_radius + p.tests.food_radius;
  return (((s.x - food.x).square() + (s.y - food.y).square()) <= touch * touch).any();
}

FoodPlacement place_food(const StateView& s, double heading_x, double heading_y, double side,
                         const ModelParams& p, Rng& rng) {
  const TestsParams& t = p.tests;
  FoodPlacement out;
  for (int draw = 0; draw < kMaxPlacementDraws; ++draw) {
    const double angle =
        side * rng.uniform(t.food_angle_min_deg, t.food_angle_max_deg) * std::numbers::pi / 180.0;
    const double dist = rng.uniform(t.food_distance_min, t.food_distance_max);
    const double c = std::cos(angle), sn = std::sin(angle);
    const double dx = c * heading_x - sn * heading_y;
    const double dy = sn * heading_x + c * heading_y;
    const double cx = ordered_mean(s.x), cy = ordered_mean(s.y);
    out.food = {cx + dist * dx, cy + dist * dy};
    // The mirror image across the axis: the angle the other way.
    out.food.decoy_x = cx + dist * (c * heading_x + sn * heading_y);
    out.food.decoy_y = cy + dist * (c * heading_y - sn * heading_x);
    const double turn = side * p.perturbation.food_direction_deg * std::numbers::pi / 180.0;
    const double speed = p.perturbation.food_speed;
    out.food.vx = speed * (std::cos(turn) * heading_x - std::sin(turn) * heading_y);
    out.food.vy = speed * (std::sin(turn) * heading_x + std::cos(turn) * heading_y);
    out.clear = !touches_food(s, out.food, p);
    if (out.clear) break;
  }
  return out;
}

FoodPlacement place_food(const StateView& s, const LocomotionResult& test1, int n,
                         const ModelParams& p, Rng& rng) {
  const double side = n < 2 ? 1.0 : -1.0;  // counter-clockwise from the axis is left
  return place_food(s, test1.heading_x, test1.heading_y, side, p, rng);
}

bool FoodTest::ends_before_step(const BodySimulation& sim, const ModelParams& p) {
  if (steps >= p.tests.food_steps) return true;
  if (!r.reached && touches_food(sim.state(), *sim.food, p)) {
    r.reached = true;
    r.steps = steps;
  }
  return r.reached && stop_at_food;
}

bool FoodTest::ends_after_step(const BodySimulation& sim) {
  if (sim.instability()) {
    // After the first touch the result is fixed; only a run measuring the skip gets here.
    if (!r.reached) r.instability = sim.instability();
    return true;
  }
  ++steps;
  return false;
}

void FoodTest::finish(const BodySimulation& sim, const ModelParams& p) {
  r.simulated = steps;
  if (!r.reached) {
    r.steps = steps;
    if (!r.instability && touches_food(sim.state(), *sim.food, p)) r.reached = true;
  }
  r.food = *sim.food;
  r.remaining = r.reached ? 0.0 : centre_of_mass_distance(sim.state(), r.food);
  done = true;
}

FoodTestResult run_food_test(BodySimulation& sim, const FoodParticle& food, const ModelParams& p,
                             bool stop_at_food) {
  sim.food = food;
  FoodTest t(stop_at_food);
  while (!t.ends_before_step(sim, p)) {
    sim.step();
    if (t.ends_after_step(sim)) break;
  }
  t.finish(sim, p);
  sim.food.reset();
  return t.r;
}

FoodTestResult unplaceable_food_test(const StateView& s, const FoodParticle& food,
                                     const ModelParams& p) {
  FoodTestResult r;
  r.food = food;
  r.steps = p.tests.food_steps;
  r.remaining = centre_of_mass_distance(s, food);
  return r;
}

}  // namespace animat
