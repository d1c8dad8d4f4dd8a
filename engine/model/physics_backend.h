// The physics-backend interface: both the native solver and the Box2D backend implement it.
// A backend is given a read-only scene and the current rest lengths, and advances the state by
// one simulation step (its sub-steps inside). State can be read and written back, which is how
// tests 2-5 restart from the snapshot taken at the end of test 1.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "engine/model/batch_physics.h"
#include "engine/model/body_scene.h"
#include "engine/model/model_params.h"

namespace animat {

class PhysicsBackend {
 public:
  virtual ~PhysicsBackend() = default;
  virtual std::string_view name() const = 0;

  // Takes a new scene (topology change) and the state to continue from. May allocate.
  virtual void set_scene(const BodyScene& scene, const BodyState& state) = 0;
  // Rest length (u) of every spring of the current scene, for the next steps. No allocation.
  virtual void set_rest_lengths(std::span<const double> rest) = 0;
  // The actuation e - c of every cell (at least num_cells entries): each spring's rest length
  // becomes (1 + A_max (act_a + act_b)) L0 (actuated_rest_lengths), until the next call. No
  // allocation.
  virtual void set_actuation(std::span<const double> act) = 0;
  // One simulation step of duration 1: the backend's sub-steps (native: physics.substeps, in
  // development physics.development_substeps; Box2D: physics.box2d.substeps), each a call of
  // substep(1 / substeps).
  // No allocation, no logging.
  virtual void step() = 0;
  // One integration sub-step of length h (steps), for benchmarks and matched comparisons.
  virtual void substep(double h) = 0;

  virtual const BodyState& state() const = 0;
  virtual void set_state(const BodyState& state) = 0;

  // Whether make_batch gives a batch now.
  virtual bool batches() const { return false; }
  // A batch of `lanes` bodies of the current scene (an adult's), each at this backend's state
  // until set; nullptr where the backend does not batch (then bodies are stepped one at a
  // time). May allocate.
  virtual std::unique_ptr<BatchPhysics> make_batch(int /*lanes*/) const { return nullptr; }
};

}  // namespace animat
