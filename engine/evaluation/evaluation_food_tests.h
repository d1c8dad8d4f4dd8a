// Tests 2-5 of one individual together: they start from one snapshot, the end of test 1, with
// the same adult body, so they run side by side as the lanes of one world (docs/batching.md);
// a lane that is done is retired. Every result is the same to the bit at every width: a width
// of 1 runs them one after another through the same code.
#pragma once

#include <functional>
#include <span>

#include "engine/evaluation/evaluation_food.h"

namespace animat {

struct FoodTestHooks {
  // Before test n runs, at its first state (in order, only where width is 1: a replay).
  std::function<void(int n, const BodySimulation&)> begin;
  // After every simulation step of a test (a replay recorder; only where width is 1).
  std::function<void(const BodySimulation&)> after_step;
  // Test n's result, in the order of n, with the simulation at its last state; returning false
  // ends the tests (an unstable test ends the evaluation).
  std::function<bool(int n, const BodySimulation&, const FoodTestResult&)> finish;
};

// Runs the tests of `placed` from `start`; sim is the adult at the end of test 1. width: lanes
// per world (1 while hooks.begin or hooks.after_step is set).
void run_food_tests(BodySimulation& sim, const SimulationSnapshot& start,
                    std::span<const FoodPlacement> placed, const ModelParams& p, int width,
                    const FoodTestHooks& hooks);

}  // namespace animat
