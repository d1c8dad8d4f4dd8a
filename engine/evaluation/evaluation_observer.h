// Watches one evaluation step by step (the replay recorder, the analyses): the evaluator
// announces each phase (development, test 1, tests 2-5) at its first state, reports every
// step, and closes the phase with what it measured. Evolution runs without one.
#pragma once

#include <string_view>

#include "engine/body/body_simulation.h"

namespace animat {

class EvaluationObserver {
 public:
  virtual ~EvaluationObserver() = default;
  // sim is at the phase's first state; food is set for tests 2-5.
  virtual void begin_phase(std::string_view name, const BodySimulation& sim,
                           const FoodParticle* food) = 0;
  virtual void after_step(const BodySimulation& sim) = 0;
  // summary: what the phase measured, or why the evaluation stopped there.
  virtual void end_phase(const BodySimulation& sim, std::string_view summary) = 0;
};

}  // namespace animat
