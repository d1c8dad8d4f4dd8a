// The native solver's batch: W lanes of one adult scene stepped together by the integrators of
// NativeBackend, every lane loop written once over the lane count (docs/batching.md). The
// kernels are compiled without floating-point contraction, so every width, and every
// instruction set the lane loops are vectorised for, rounds alike.
#pragma once

#include <vector>

#include "engine/model/batch_physics.h"
#include "engine/model/model_params.h"
#include "physics_native/native_batch_forces.h"
#include "physics_native/native_batch_solve.h"

namespace animat {

class NativeBatch final : public BatchPhysics {
 public:
  // Every lane starts at `start`. Allocates; step() never does.
  NativeBatch(const BodyScene& scene, const PhysicsParams& p, const BodyState& start, int lanes);

  int lanes() const override { return static_cast<int>(lane_state_.size()); }
  void set_state(int lane, const BodyState& state) override;
  void set_rest_lengths(int lane, std::span<const double> rest) override;
  void set_actuation(int lane, std::span<const double> act) override;
  void step() override;
  const BodyState& state(int lane) const override { return lane_state_[lane]; }
  void retire(int lane) override;
  // Lanes stepped now (the live ones, packed once at most half the width was live).
  int width() const { return w_; }

 private:
  void substep(double h);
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
