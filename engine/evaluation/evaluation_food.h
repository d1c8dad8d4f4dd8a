// Tests 2-5 of docs/model.md section 10: from the state at the end of test 1, a food particle is
// placed left (tests 2, 3) or right (4, 5) of the main axis; the body swims until a cell's
// circle touches it or the test's steps run out.
#pragma once

#include <array>

#include "base/rng.h"
#include "engine/body/body_simulation.h"
#include "engine/evaluation/evaluation_locomotion.h"
#include "engine/evaluation/evaluation_result.h"
#include "engine/model/model_params.h"

namespace animat {

// Draws of a placement before a test gives up on finding one clear of the body.
inline constexpr int kMaxPlacementDraws = 64;

struct FoodPlacement {
  FoodParticle food;
  // False when every draw touched the body: the test is then scored as not reached at the
  // particle's distance, without simulation (food placed on the body proves nothing).
  bool clear = true;
};

struct FoodTestResult {
  double remaining = 0.0;  // u, d_n: centre of mass to the particle; 0 once a cell touched it
  int steps = 0;           // t_n
  int simulated = 0;       // steps actually simulated (t_n, or more without stop_at_food)
  bool reached = false;
  std::optional<Instability> instability;
  FoodParticle food;  // where the particle was at the end (it moves at perturbation.food_speed)
};

// u: distance from the body's centre of mass to the particle.
double centre_of_mass_distance(const StateView& s, const FoodParticle& food);
// Whether some cell's circle touches the particle.
bool touches_food(const StateView& s, const FoodParticle& food, const ModelParams& p);

// Where a food test puts the particle: an angle off the main axis (`side` +1 left, -1 right)
// and a distance from the centre of mass drawn from `rng`, relative to `heading`. A draw whose
// particle touches the body is drawn again, up to kMaxPlacementDraws times.
FoodPlacement place_food(const StateView& s, double heading_x, double heading_y, double side,
                         const ModelParams& p, Rng& rng);
// Test n (0..3) of an evaluation: left for tests 2, 3, right for 4, 5, off test 1's main axis.
FoodPlacement place_food(const StateView& s, const LocomotionResult& test1, int n,
                         const ModelParams& p, Rng& rng);

// One food test, step by step, on a simulation that may be a lane of a world: the one rule of
// when a test ends and what it measured. With stop_at_food false it runs all tests.food_steps
// even after the particle is reached (same result: t_n and d_n are taken at the first touch),
// to measure what stopping saves.
// The particle is the simulation's own (`sim.food`), which moves with it.
struct FoodTest {
  explicit FoodTest(bool stop_at_food) : stop_at_food(stop_at_food) {}
  bool stop_at_food = true;
  FoodTestResult r;
  int steps = 0;
  bool done = false;

  // Before a step: whether the test ends here (the particle touched, or the steps used up).
  bool ends_before_step(const BodySimulation& sim, const ModelParams& p);
  // After a step: whether the guard ended it.
  bool ends_after_step(const BodySimulation& sim);
  // The result, from the simulation's last state.
  void finish(const BodySimulation& sim, const ModelParams& p);
};

// Runs one food test from the simulation's current state (restored to the end of test 1), in
// the simulation's own world.
FoodTestResult run_food_test(BodySimulation& sim, const FoodParticle& food, const ModelParams& p,
                             bool stop_at_food = true);

// The result of a test whose placement was not clear of the body: not reached, the whole
// test's steps, d_n the particle's distance.
FoodTestResult unplaceable_food_test(const StateView& s, const FoodParticle& food,
                                     const ModelParams& p);

}  // namespace animat
