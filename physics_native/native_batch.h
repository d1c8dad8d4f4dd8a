// The native solver: W lanes of one scene stepped together by semi-implicit Euler (quadratic
// drag linearised implicitly), velocity Verlet or RK4, in sub-steps; NativeBackend is one lane.
// Every lane loop is written once over the lane count (docs/batching.md), with no sum across
// lanes, and compiled without floating-point contraction, so every width, and every instruction
// set the lane loops are vectorised for, rounds alike.
#pragma once

#include <vector>

#include "engine/model/batch_physics.h"
#include "engine/model/force_laws.h"
#include "engine/model/model_params.h"
#include "physics_native/native_batch_forces.h"
#include "physics_native/native_batch_solve.h"

namespace animat {

class NativeBatch final : public BatchPhysics {
 public:
  // Every lane starts at `start`; a development scene has developmental drag and its own
  // sub-step count. Allocates; step() never does.
  NativeBatch(const BodyScene& scene, const PhysicsParams& p, const BodyState& start, int lanes);

  int lanes() const override { return static_cast<int>(lane_state_.size()); }
  void set_state(int lane, const BodyState& state) override;
  void set_rest_lengths(int lane, std::span<const double> rest) override;
  void set_actuation(int lane, std::span<const double> act) override;
  void step() override;
  // One sub-step of length h (steps) instead of a whole step.
  void substep(double h);
  // The total force and the per-cell drag blocks of a one-lane batch at state s, as a sub-step
  // computes them (for the tests of the single-body backend).
  void evaluate(const BodyState& s, ForceBuffer& total, DragJacobian* jacobian);
  const BodyState& state(int lane) const override { return lane_state_[lane]; }
  void retire(int lane) override;
  // Lanes stepped now (the live ones, packed once at most half the width was live).
  int width() const { return w_; }

 private:
  void begin_step();
  void end_step();
  void integrate(double h);
  void substep_semi_implicit_euler(double h);
  void substep_velocity_verlet(double h);
  void substep_rk4(double h);
  void write_slot(int lane);
  void read_slot(int lane);
  void pack();

  BodyScene scene_;
  PhysicsParams p_;
  int n_ = 0, w_ = 0;
  std::vector<int> slot_;  // lane -> its slot, -1 once retired
  std::vector<BodyState> lane_state_;
  std::vector<char> rest_given_;           // the lane's last call was set_rest_lengths
  std::vector<std::vector<double>> rest_;  // u, those rest lengths
  BatchState s_, stage_;
  BatchForces forces_;
  BatchForceOut f_;
  BatchDragSolve solve_;
  std::vector<double> act_;  // e - c, [cell * w + slot]
  std::vector<double> dvx_, dvy_, sum_x_, sum_y_, sum_fx_, sum_fy_;
};

}  // namespace animat
