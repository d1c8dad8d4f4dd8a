// The implicit drag solve of the semi-implicit Euler step for W lanes of one topology:
// (I + hm D_i) on each cell's own block, hm G_e coupling the two ends of each outline edge,
// solved exactly by block Gaussian elimination (2x2 blocks). The elimination order and where
// fill-in appears depend on the topology alone, so they are found once per batch (minimum
// degree, ties to a cell the previous pivot left alone, then to the lower index); every outline, a
// ring, a line, a ring with tails or several cycles, is then solved by one fixed sequence of block
// operations, each over the lanes with the lane innermost and no sum across lanes
// (docs/batching.md).
#pragma once

#include <span>
#include <vector>

#include "physics_native/native_forces.h"

namespace animat {

class DragSolve {
 public:
  // The elimination of a body of num_cells cells coupled along the outline edges whose ends are
  // given; allocates.
  void prepare(int num_cells, std::span<const int> ends_a, std::span<const int> ends_b);
  // Sizes the work arrays for `lanes` lanes (they only ever shrink after the first call, so a
  // batch that packs its lanes closer does not allocate).
  void set_lanes(int lanes);
  // dv = (I + hm G)^-1 hm F per lane, G the drags' Jacobian of f; with coupled = false only
  // each cell's own block (drag_solve.mode: cell_blocks). dv: [cell * lanes + lane].
  void solve(double hm, bool coupled, const WorldForces& f, std::vector<double>& dvx,
             std::vector<double>& dvy, LaneTarget target = lane_target());
  int num_fill() const { return num_pairs_ - num_edges_; }  // blocks created by the elimination

 private:
  template <int W>
  void solve_lanes(double hm, bool coupled, const WorldForces& f, double* dvx, double* dvy);

  struct Pivot {
    int cell, nb_begin, nb_end, up_begin, up_end;
  };
  // A block is stored as A[lo][hi], lo < hi its cells; flip: the one wanted is its transpose.
  struct Neighbour {
    int cell, pair;  // a cell eliminated later, and its block with the pivot, A[pivot][cell]
    bool flip;
  };
  // A Schur-complement update: A[j][k] -= U_pj^T W_pk for neighbours j, k of the pivot
  // (indices into nbs_); pair < 0: j = k, the cell's own block.
  struct Update {
    int j, k, pair;
    bool flip;
  };
  int n_ = 0, w_ = 0, num_edges_ = 0, num_pairs_ = 0;
  std::vector<int> edge_pair_;  // outline edge -> its block
  std::vector<Pivot> pivots_;   // in elimination order
  std::vector<Neighbour> nbs_;
  std::vector<Update> ups_;
  // Per cell and lane: the own block (symmetric), its inverse, the right-hand side.
  std::vector<double> dxx_, dxy_, dyy_, ixx_, ixy_, iyy_, rx_, ry_;
  // Per block and lane: U (the upper block, general 2x2, row-major) and W = D_p^-1 U.
  std::vector<double> u_[4], m_[4];
};

}  // namespace animat
