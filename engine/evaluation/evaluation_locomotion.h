// Test 1 of docs/model.md section 10 (free swimming without food) and the viability checks that
// need a simulation (section 7: (ii) development has settled, (iii) the body actuates).
#pragma once

#include <optional>

#include "engine/body/body_simulation.h"
#include "engine/model/instability_guard.h"
#include "engine/model/model_params.h"

namespace animat {

struct LocomotionResult {
  double displacement = 0.0;                // u, net displacement of the centre of mass
  double heading_x = 1.0, heading_y = 0.0;  // unit main axis: motion over the last steps
  bool outputs_vary = false;                // viability (iii)
  std::optional<Instability> instability;

  bool viable() const { return outputs_vary && !instability; }
};

// Viability (ii): no division in the last tests.settle_steps steps of development. Call after
// development.
bool development_settled(const BodySimulation& sim, const ModelParams& p);

// Viability (iii) counts the outputs after steps actuation_window_start(p) .. the end of test 1
// (step 0 is test 1's first): the last tests.actuation_window of it, at least one step.
int actuation_window_start(const ModelParams& p);

// Runs tests.locomotion_steps steps of the matured body from its current state.
LocomotionResult run_locomotion_test(BodySimulation& sim, const ModelParams& p);

// Viability (iii) before test 1, from the controller alone (test 1's inputs do not depend on
// the physics): the outputs_vary that run_locomotion_test would find, unless the guard stops
// the test first. Stops at the first step where an output varies; the simulation is unchanged.
bool outputs_vary_in_locomotion_test(BodySimulation& sim, const ModelParams& p);

}  // namespace animat
