// Simulations whose physics is one batch (engine/model/batch_physics.h): each lane is a
// BodySimulation of its own (its controller, its food, its guard) over a LaneBackend, and all
// of them step together: every live lane senses, steps its controller and actuates, the batch
// steps the physics of all, and every lane runs its guard.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "engine/body/body_simulation.h"

namespace animat {

// One lane of a batch behind the backend interface. step() and substep() belong to the batch
// (step_lanes), so calling them on a lane is an error; the scene is the batch's.
class LaneBackend final : public PhysicsBackend {
 public:
  LaneBackend(BatchPhysics& batch, int lane) : batch_(&batch), lane_(lane) {}

  std::string_view name() const override { return "lane"; }
  void set_scene(const BodyScene& scene, const BodyState& state) override;
  void set_rest_lengths(std::span<const double> rest) override {
    batch_->set_rest_lengths(lane_, rest);
  }
  void set_actuation(std::span<const double> act) override { batch_->set_actuation(lane_, act); }
  void step() override;
  void substep(double h) override;
  const BodyState& state() const override { return batch_->state(lane_); }
  void set_state(const BodyState& state) override { batch_->set_state(lane_, state); }

 private:
  BatchPhysics* batch_;
  int lane_;
};

// The lanes of one batch: simulations copied from an adult, lane i over lane i of the batch.
struct BatchedSimulations {
  std::unique_ptr<BatchPhysics> batch;
  std::vector<BodySimulation> lanes;
  std::vector<char> live;  // stepped by step_lanes until retired

  // `lanes` simulations of `adult`, or none (empty) where its backend does not batch.
  static BatchedSimulations of(const BodySimulation& adult, int lanes);
  bool empty() const { return lanes.empty(); }
  // Stops stepping lane i (its result is taken).
  void retire(int i);
  // One step of every live lane; a lane whose guard stops it stays live until retired (its
  // instability() says so, and step_lanes steps it no further).
  void step();
};

}  // namespace animat
