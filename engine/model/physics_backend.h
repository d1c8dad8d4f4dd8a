// The physics-backend interface, which the native solver and the Box2D backend implement: a
// world of lanes() bodies of one scene, stepped together. Development, test 1 and replays use
// one lane; the food tests of an individual, which start from one snapshot with the same adult
// body, run as the lanes of one world (docs/batching.md). A lane's result does not depend on how
// many lanes the world has or on what the others hold, to the bit.
#pragma once

#include <memory>
#include <span>
#include <string_view>

#include "engine/model/body_scene.h"
#include "engine/model/model_params.h"

namespace animat {

class PhysicsBackend {
 public:
  virtual ~PhysicsBackend() = default;
  virtual std::string_view name() const = 0;
  // An empty world of the same backend and parameters (its lanes come with set_scene).
  virtual std::unique_ptr<PhysicsBackend> new_world() const = 0;

  // A new scene (a topology change) for `lanes` bodies, each continuing from `state`, none
  // retired. May allocate.
  virtual void set_scene(const BodyScene& scene, const StateView& state, int lanes = 1) = 0;
  virtual int lanes() const = 0;
  // Rest length (u) of every spring of the lane, for the next steps. No allocation.
  virtual void set_rest_lengths(int lane, std::span<const double> rest) = 0;
  // The actuation e - c of every cell of the lane (at least num_cells entries): each spring's
  // rest length becomes (1 + A_max (act_a + act_b)) L0 (actuated_rest_lengths), until the next
  // call. No allocation.
  virtual void set_actuation(int lane, std::span<const double> act) = 0;
  // The lane is done: it is no longer stepped and its state stays as it is (a backend may pack
  // the live lanes closer, so a retired lane costs nothing).
  virtual void retire(int lane) = 0;
  // One simulation step of duration 1 of every live lane: the backend's sub-steps (native:
  // physics.substeps, in development physics.development_substeps; Box2D: physics.box2d.substeps),
  // each a call of substep(1 / substeps). No allocation, no logging.
  virtual void step() = 0;
  // One integration sub-step of length h (steps), for benchmarks and matched comparisons.
  virtual void substep(double h) = 0;

  // The lane's state where the world keeps it (no copy).
  virtual StateView state(int lane) const = 0;
  virtual void set_state(int lane, const StateView& state) = 0;
};

}  // namespace animat
