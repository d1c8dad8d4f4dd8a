// Tests 2-5 of MODEL.md section 6: from the state at the end of test 1, a food particle is
// placed left (tests 2, 3) or right (4, 5) of the main axis; the body swims until a cell's
// circle touches it or the test's steps run out.
#pragma once

#include <array>

#include "engine/body_simulation.h"
#include "engine/evaluation_locomotion.h"
#include "engine/evaluation_result.h"
#include "engine/model_params.h"
#include "genome/rng.h"

namespace animat {

struct FoodTestResult {
  double remaining = 0.0;  // u, d_n: gap between the nearest cell's circle and the particle
  int steps = 0;           // t_n
  int simulated = 0;       // steps actually simulated (t_n, or more without stop_at_food)
  bool reached = false;
  std::optional<Instability> instability;
};

// Where test n (0..3) puts the particle: angle and distance drawn from `rng`, relative to the
// centre of mass and the main axis of the test-1 result.
FoodParticle place_food(const BodyState& s, const LocomotionResult& test1, int n,
                        const TestsParams& t, Rng& rng);

// Runs one food test from the simulation's current state (restored to the end of test 1).
// With stop_at_food false it runs all tests.food_steps even after the particle is reached
// (same result: t_n and d_n are taken at the first touch), to measure what stopping saves.
FoodTestResult run_food_test(BodySimulation& sim, const FoodParticle& food, const ModelParams& p,
                             bool stop_at_food = true);

}  // namespace animat
