// The native force evaluation for bodies of at most 32 cells with AVX-512: every cell quantity
// lives in four vector registers, springs are processed eight at a time, and nothing is
// scattered through memory. Springs are grouped so that the sixteen ends of a group are sixteen
// different cells (a matching); a group's forces then land in the cell registers by one
// permutation and one masked add per register. Chamber areas are summed around each chamber's
// cells (eight chambers at a time), and each spring reads the pressure difference across it
// from registers. Same forces as NativeForces' portable path to round-off (tested); only the
// order of the additions into each cell differs. Built only where the compiler targets AVX-512.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/model/body_scene.h"
#include "engine/model/force_laws.h"
#include "engine/model/model_params.h"
#include "physics_native/native_drag_solve.h"

#if defined(__AVX512F__)
#include <immintrin.h>

namespace animat {

// One cell quantity: cells 8r..8r+7 in register r (cells past the body read as 0).
struct LaneCells {
  __m512d r[4];
};

class SpringLanes {
 public:
  // Whether the scene fits the lanes (<= 32 cells, <= 62 chambers).
  static bool supports(const BodyScene& scene);
  // Groups springs and chambers; allocates. Requires supports(scene).
  void prepare(const BodyScene& scene, const PhysicsParams& p);
  // Rest lengths (u) per spring in scene order: copied into the lanes, and each chamber's
  // target area A0 s^2 computed from them (they are constant over a step's sub-steps).
  void set_rest_lengths(std::span<const double> rest);
  // The same from the cells' actuation e - c: rest = (1 + A_max (act_a + act_b)) L0 in each
  // lane, and s = 1 + A_max (act_a + act_b) averaged around each chamber, from four registers.
  void set_actuation(std::span<const double> act);
  // total = springs + fluid drag + chamber pressure (development drag is added by the caller);
  // jac (if given) = the fluid drag's per-cell blocks; oxx/oxy/oyy[k] get outline edge k's
  // block for the coupled drag solve.
  void evaluate(const BodyState& s, ForceBuffer& total, DragJacobian* jac, double* oxx, double* oxy,
                double* oyy);
  // One semi-implicit Euler step of length h (hm = h / cell mass) with each cell's own drag block
  // (DragImplicit::kCellBlocks) on an adult body, without leaving the registers between the
  // forces and the new state. Same result as evaluate + DragSolver + the update to round-off.
  void step_cell_blocks(BodyState& s, double h, double hm);
  // The semi-implicit Euler system of an adult body for DragSolver::solve_assembled: fills
  // sys's a, i, p, g and dv as DragSolver::assemble would from evaluate's forces and blocks
  // (to round-off), without the forces and blocks leaving the registers.
  void assemble(const BodyState& s, double hm, DragSolver& sys, Eigen::ArrayXd& dvx,
                Eigen::ArrayXd& dvy);

 private:
  void store_target(int g, __m512d ratio);
  // Per lane: what each end receives (ax_ .. by_) and the drag blocks (gxx_ .. gyy_).
  void lane_forces(const BodyState& s);
  // lane_forces, then each cell's total force (f: x, y) and drag block (j: xx, xy, yy).
  void gather_forces(const BodyState& s, LaneCells (&f)[2], LaneCells (&j)[3]);

  int num_cells_ = 0, num_groups_ = 0, num_drag_groups_ = 0, num_chamber_groups_ = 0;
  double k_ = 0.0, c_ = 0.0, actuation_max_ = 0.0;
  // Per lane (group * 8 + lane): spring index (-1 padding; rest_source_ 0), end cells, chamber
  // on either side (63: none), drag coefficients (0 off the outline), rest length (u).
  std::vector<int> spring_, rest_source_;
  std::vector<std::int64_t> a_, b_, left_, right_;
  std::vector<double> drag_t_, drag_n_, rest_, rest0_;
  // Per group and cell register r (cells 8r..8r+7): for each cell, the lane of the group's
  // 16 ends (0-7 end a, 8-15 end b) that lands on it, and the mask of cells that get one.
  std::vector<std::int64_t> scatter_idx_;
  std::vector<std::uint8_t> scatter_hit_;
  // Lane of outline edge k.
  std::vector<int> outline_lane_;
  // Chambers in groups of eight, group g with size_[g] corners: corner m of lane l at
  // corner_[(offset_[g] + m) * 8 + l] (padded by repeating the first corner), and the edge
  // from it at edge_[same] with its 1 / L0 (0 for padding). Per chamber lane: k_p / 2 (0 for
  // padding), 1 / (2 A0 s^2), A0 (u^2), 1 / number of edges, and 1 for padding lanes (their s).
  std::vector<int> chamber_size_, chamber_offset_, edge_;
  std::vector<std::int64_t> corner_;
  std::vector<double> half_kp_, half_inv_target_, area0_, inv_count_, scale_offset_;
  std::vector<double> edge_inv_rest0_;
  // For set_actuation: per corner slot, how many of the two chamber edges at it count (edges of
  // L0 = 0 do not, as in the mean of L_rest / L0); per chamber lane, how many edges count.
  std::vector<double> corner_weight_, edge_weight_;
  // Work arrays per lane: what end a and end b receive (x, y), and the drag blocks.
  std::vector<double> ax_, ay_, bx_, by_, gxx_, gxy_, gyy_;
};

}  // namespace animat
#endif  // __AVX512F__
