// The native solver's hot path: every force source of the current phase summed in one pass over
// the springs, so each cell is written once per spring instead of once per source. It computes
// the same forces as the shared force laws (engine/model/force_laws.h), which remain the per-source
// reference; a test holds the two equal to round-off.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "engine/model/body_scene.h"
#include "engine/model/force_laws.h"
#include "engine/model/model_params.h"
#include "physics_native/native_drag_solve.h"
#include "physics_native/native_lanes.h"

namespace animat {

// kFastest takes the AVX-512 lanes where SpringLanes::supports the scene, else the portable
// loops; kPortable always the portable loops (the two are tested against each other).
enum class ForcePath { kFastest, kPortable };

class NativeForces {
 public:
  // Derives index arrays from the scene; rest lengths start at L0. Allocates; evaluate() never
  // does.
  void prepare(const BodyScene& scene, const PhysicsParams& p,
               ForcePath path = ForcePath::kFastest);
  // Rest lengths (u) per spring, used by every evaluate() until the next call.
  void set_rest_lengths(std::span<const double> rest);
  // Rest lengths from the cells' actuation e - c (actuated_rest_lengths); the lanes compute them,
  // and the chambers' target areas, from the activations directly.
  void set_actuation(std::span<const double> act);
  // total = springs + fluid drag + (development drag | chamber pressure); jac gets the drags'
  // per-cell diagonal blocks and outline_jacobian() the per-edge blocks.
  void evaluate(const BodyState& s, ForceBuffer& total, DragJacobian* jac);
  bool uses_lanes() const { return use_lanes_; }
  // Whether step_cell_blocks is available: the lanes, an adult body, DragImplicit::kCellBlocks.
  bool fuses_cell_block_step() const;
  // Semi-implicit Euler step of length h (hm = h / cell mass) with per-cell drag blocks, the
  // forces never leaving the registers. Requires fuses_cell_block_step().
  void step_cell_blocks(BodyState& s, double h, double hm);
  // Whether assemble is available: the lanes and an adult body.
  bool fuses_assembly() const { return use_lanes_ && !development_; }
  // The semi-implicit Euler system for DragSolver::solve_assembled, filled straight from the
  // lanes' registers. Requires fuses_assembly(); outline_jacobian()'s blocks are not updated.
  void assemble(const BodyState& s, double hm, DragSolver& sys, Eigen::ArrayXd& dvx,
                Eigen::ArrayXd& dvy);
  // The workspace view the coupled drag solve reads (outline list, end cells, edge blocks).
  const ForceWorkspace& outline_jacobian() const { return ws_; }

 private:
  PhysicsParams p_;
  bool development_ = false, use_lanes_ = false;
#if defined(__AVX512F__)
  SpringLanes lanes_;
#endif
  std::vector<double> rest_;  // u, per spring (the portable loops' copy)
  std::vector<Edge> springs_;
  std::vector<double> rest0_;  // u, L0 per spring
  int num_cells_ = 0, num_springs_ = 0, num_chambers_ = 0;
  ForceWorkspace ws_;  // a, b, outline, oxx/oxy/oyy reused from the shared layout
  // Per spring: drag coefficients (0 off the outline), chamber on each side (num_chambers_ = none).
  Eigen::ArrayXd drag_t_, drag_n_, inv_rest0_;
  std::vector<int> left_, right_;
  // Spring end indices padded to whole vectors, and both ends' x, y, vx, vy per spring.
  std::vector<int> a_pad_, b_pad_;
  Eigen::ArrayXd xa_, ya_, vxa_, vya_, xb_, yb_, vxb_, vyb_;
  // Per spring work arrays: spring force, shared (drag) force, edge vector, drag Jacobian block,
  // cross product of the ends, L_rest / L0.
  Eigen::ArrayXd sx_, sy_, px_, py_, ex_, ey_, gxx_, gxy_, gyy_, cross_, ratio_;
  // Per chamber (+1 for "none"): twice the area, the sum of L_rest / L0, the pressure / 2;
  // and 1 / number of edges and A0 (u^2).
  Eigen::ArrayXd twice_, ratio_sum_, pressure_, inv_count_, area0_;
};

}  // namespace animat
