// The native solver behind the backend interface: one body, the native batch (native_batch.h)
// at one lane, so a body steps by the same code, to the bit, alone or in a batch of any width.
// Model (scene, parameters) is read-only during a step; all buffers are sized in set_scene,
// so step() never allocates.
#pragma once

#include <memory>
#include <vector>

#include "engine/model/force_laws.h"
#include "engine/model/physics_backend.h"
#include "physics_native/native_batch.h"

namespace animat {

// Each force source in its own buffer, and their sum.
struct ForceSources {
  ForceBuffer spring, drag, dev_drag, pressure, total;

  void resize(int n) {
    for (ForceBuffer* b : {&spring, &drag, &dev_drag, &pressure, &total}) b->resize(n);
  }
};

class NativeBackend final : public PhysicsBackend {
 public:
  explicit NativeBackend(const PhysicsParams& params) : params_(params) {}

  std::string_view name() const override { return "native"; }
  void set_scene(const BodyScene& scene, const BodyState& state) override;
  void set_rest_lengths(std::span<const double> rest) override;
  void set_actuation(std::span<const double> act) override;
  void step() override { body_->step(); }
  void substep(double h) override { body_->substep(h); }
  const BodyState& state() const override { return body_->state(0); }
  void set_state(const BodyState& state) override { body_->set_state(0, state); }
  // A NativeBatch of the current adult scene at the current state; nullptr in development.
  std::unique_ptr<BatchPhysics> make_batch(int lanes) const override;
  bool batches() const override { return !scene_.development; }

  // Forces at a state with the current scene and rest lengths, every source separately, by the
  // shared force laws (the reference the solver is tested against).
  void evaluate_forces(const BodyState& s, ForceSources& out, DragJacobian* jacobian = nullptr);
  // The total force and per-cell drag blocks as the integrators compute them.
  void evaluate_total(const BodyState& s, ForceBuffer& total, DragJacobian* jacobian = nullptr) {
    body_->evaluate(s, total, jacobian);
  }
  const BodyScene& scene() const { return scene_; }

 private:
  PhysicsParams params_;
  BodyScene scene_;
  std::unique_ptr<NativeBatch> body_;
  // For the reference (evaluate_forces): the rest lengths, or the last actuation they still have
  // to be computed from.
  std::vector<double> rest_, act_;
  bool rest_from_act_ = false;
  ForceWorkspace workspace_;
};

}  // namespace animat
