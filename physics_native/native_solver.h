// The native solver: a world of W lanes of one scene stepped together by semi-implicit Euler
// (quadratic drag linearised implicitly), velocity Verlet or RK4, in sub-steps. One body is
// W = 1. Every lane loop is written once over the lane count (docs/batching.md), with no sum
// across lanes, and compiled without floating-point contraction, so every width, and every
// instruction set the lane loops are vectorised for, rounds alike. The lanes' states live in the
// solver's arrays, lane innermost, and are read where they are (state() is a strided view).
#pragma once

#include <memory>
#include <vector>

#include "engine/model/model_params.h"
#include "engine/model/physics_backend.h"
#include "physics_native/native_drag_solve.h"
#include "physics_native/native_forces.h"

namespace animat {

class NativeSolver final : public PhysicsBackend {
 public:
  explicit NativeSolver(const PhysicsParams& p) : p_(p) {}

  std::string_view name() const override { return "native"; }
  std::unique_ptr<PhysicsBackend> new_world() const override {
    return std::make_unique<NativeSolver>(p_);
  }
  // A development scene has developmental drag and its own sub-step count. Allocates; step()
  // never does.
  void set_scene(const BodyScene& scene, const StateView& state, int lanes = 1) override;
  int lanes() const override { return static_cast<int>(slot_.size()); }
  void set_rest_lengths(int lane, std::span<const double> rest) override;
  void set_actuation(int lane, std::span<const double> act) override;
  void retire(int lane) override;
  void step() override;
  void substep(double h) override;
  StateView state(int lane) const override;
  void set_state(int lane, const StateView& state) override;

  // Lanes stepped now (the live ones, packed once at most half the width was live).
  int width() const { return w_; }
  const BodyScene& scene() const { return scene_; }

 private:
  void size_arrays();
  void begin_step(LaneTarget t);
  void integrate(double h, LaneTarget t);
  void substep_semi_implicit_euler(double h, LaneTarget t);
  void substep_velocity_verlet(double h, LaneTarget t);
  void substep_rk4(double h, LaneTarget t);
  void write_slot(int slot, const StateView& s);
  void pack();

  PhysicsParams p_;
  BodyScene scene_;
  int n_ = 0, w_ = 0;
  std::vector<int> slot_;                  // lane -> its slot, -1 once retired
  std::vector<BodyState> retired_;         // a retired lane's last state
  std::vector<char> rest_given_;           // the lane's last call was set_rest_lengths
  std::vector<std::vector<double>> rest_;  // u, those rest lengths
  WorldState s_, stage_;
  NativeForces forces_;
  WorldForces f_;
  DragSolve solve_;
  std::vector<double> act_;  // e - c, [cell * w + slot]
  std::vector<double> dvx_, dvy_, sum_x_, sum_y_, sum_fx_, sum_fy_;
};

}  // namespace animat
