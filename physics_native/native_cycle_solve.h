// Direct solve of the coupled implicit-drag system when the outline is one simple cycle (the
// usual adult body): the system is then block-cyclic-tridiagonal in the outline cells (2x2
// blocks), solved exactly in O(cells) by eliminating one cell and running the block Thomas
// algorithm along the rest, from both ends at once (a twisted factorisation), the two chains
// side by side in the two lanes of a vector (BM_CoupledDragSolve 456 -> 370 ns, A/B), each
// carrying the adjugate products of its last row and 1/det, so that the chain from row to row
// is a multiply-add, a determinant and a division, and keeping both chains' rows pair by pair
// in whole vectors (380 -> 305 ns). Cells off the outline carry no coupling.
// Other outlines (trees, pinched outlines during development) are left to conjugate gradients.
#pragma once

#include <emmintrin.h>
#include <Eigen/Core>
#include <array>
#include <span>
#include <vector>

#include "engine/model/force_laws.h"

namespace animat {

class OutlineCycle {
 public:
  // Finds the cycle formed by the given outline edges (indices into ws.outline); false (and
  // unusable) when they do not form one.
  bool prepare(const ForceWorkspace& ws, std::span<const int> edges, int num_cells);
  bool usable() const { return !cells_.empty(); }

  // Solves (D + coupling) x = r on the cycle cells, D the cells' own blocks (dxx, dxy, dyy),
  // the coupling hm G_e per outline edge (gxx, gxy, gyy, indexed like ws.outline). Other cells
  // are left as they are in x. No allocation.
  void solve(const Eigen::ArrayXd& dxx, const Eigen::ArrayXd& dxy, const Eigen::ArrayXd& dyy,
             const Eigen::ArrayXd& gxx, const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy,
             const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry, Eigen::ArrayXd& x,
             Eigen::ArrayXd& y);

 private:
  std::vector<int> cells_;  // c_0 .. c_{m-1} around the outline
  std::vector<int> edges_;  // outline index of the edge c_i -- c_{i+1 mod m}
  // Two chain rows side by side, one per vector lane: the sweep factor (a general 2x2 block,
  // row-major) and the reduced right-hand side (2x3, row-major: the right-hand side, then
  // x_0's two coefficients), entry by entry.
  struct RowPair {
    __m128d c[4];
    __m128d r[6];
  };
  std::vector<RowPair> pairs_;
};

}  // namespace animat
