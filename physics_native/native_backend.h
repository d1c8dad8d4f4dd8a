// The native solver: the shared force laws, summed per source, integrated by semi-implicit
// Euler (quadratic drag linearised implicitly), velocity Verlet or RK4, in sub-steps.
// Model (scene, parameters) is read-only during a step; all buffers are sized in set_scene,
// so step() never allocates.
#pragma once

#include <vector>

#include "engine/model/force_laws.h"
#include "engine/model/physics_backend.h"
#include "physics_native/native_drag_solve.h"
#include "physics_native/native_forces.h"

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
  explicit NativeBackend(const PhysicsParams& params, ForcePath path = ForcePath::kFastest)
      : params_(params), path_(path) {}

  std::string_view name() const override { return "native"; }
  void set_scene(const BodyScene& scene, const BodyState& state) override;
  void set_rest_lengths(std::span<const double> rest) override;
  void set_actuation(std::span<const double> act) override;
  void step() override;
  void substep(double h) override;
  const BodyState& state() const override { return state_; }
  void set_state(const BodyState& state) override { state_ = state; }
  // A NativeBatch of the current adult scene at the current state; nullptr in development.
  std::unique_ptr<BatchPhysics> make_batch(int lanes) const override;
  // Where the single-body kernels are the AVX-512 lanes (an -march=native build on such a CPU,
  // bodies of up to 32 cells), one body at a time is faster than lanes of a batch, so the
  // backend batches only where they are not (docs/batching.md, "When the native backend
  // batches"). make_batch gives a batch either way.
  bool batches() const override { return !scene_.development && !fast_.uses_lanes(); }

  // Forces at a state with the current scene and rest lengths, every source separately, by the
  // shared force laws (the reference the fused hot path is tested against).
  void evaluate_forces(const BodyState& s, ForceSources& out, DragJacobian* jacobian = nullptr);
  // The total force as the integrators compute it (fused, one pass over the springs).
  void evaluate_total(const BodyState& s, ForceBuffer& total, DragJacobian* jacobian = nullptr) {
    fast_.evaluate(s, total, jacobian);
  }
  const BodyScene& scene() const { return scene_; }
  bool uses_lanes() const { return fast_.uses_lanes(); }
  int last_drag_iterations() const { return drag_solver_.last_iterations; }

 private:
  void substep_semi_implicit_euler(double h);
  void substep_velocity_verlet(double h);
  void substep_rk4(double h);
  // The state plus h times the derivative (v, F / m) held in k.
  void advance(const BodyState& from, double h, const BodyState& rate, const ForceBuffer& force,
               BodyState& to) const;

  PhysicsParams params_;
  ForcePath path_;
  BodyScene scene_;
  std::vector<double> rest_;
  // The last actuation, and whether rest_ still has to be computed from it (the hot path takes
  // the activations; only evaluate_forces, the per-source reference, reads rest_).
  std::vector<double> act_;
  bool rest_from_act_ = false;
  BodyState state_;
  // Work buffers, sized by set_scene.
  ForceWorkspace workspace_;
  NativeForces fast_;
  ForceSources forces_;
  DragJacobian jacobian_;
  BodyState stage_, sum_;
  ForceBuffer sum_force_;
  DragSolver drag_solver_;
  Eigen::ArrayXd dv_x_, dv_y_;
};

}  // namespace animat
