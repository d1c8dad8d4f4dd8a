// Direct solve of the coupled implicit-drag system on any outline whose graph is a forest plus
// at most one simple cycle: a line of cells, a ring, a ring with tails. The coupling follows
// the outline edges, so eliminating a cell with one remaining outline edge (a leaf) folds it
// into its neighbour exactly, with no fill-in (block Gaussian elimination on a tree); what
// remains is either nothing or one simple cycle, solved by OutlineCycle. The elimination order
// depends on the topology only and is found once per scene; independent leaves are folded two
// at a time, one per vector lane. Outlines with more than one cycle are left to conjugate
// gradients.
#pragma once

#include <emmintrin.h>
#include <Eigen/Core>

#include <array>
#include <vector>

#include "engine/model/force_laws.h"
#include "physics_native/native_cycle_solve.h"

namespace animat {

class OutlineElimination {
 public:
  // Finds the elimination order; false (and unusable) when the outline has two or more cycles.
  bool prepare(const ForceWorkspace& ws, int num_cells);
  bool usable() const { return usable_; }
  bool has_cycle() const { return cycle_.usable(); }
  int num_leaves() const { return static_cast<int>(leaves_.size()); }  // cells eliminated

  // Solves (D + coupling) x = r like OutlineCycle::solve, on every outline cell; other cells are
  // left as they are in x. No allocation.
  void solve(const Eigen::ArrayXd& dxx, const Eigen::ArrayXd& dxy, const Eigen::ArrayXd& dyy,
             const Eigen::ArrayXd& gxx, const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy,
             const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry, Eigen::ArrayXd& x,
             Eigen::ArrayXd& y);

 private:
  struct Leaf {
    int cell, parent, edge;  // edge: outline index of cell -- parent
  };
  // A step of the elimination: leaves_[first], or leaves_[first] and leaves_[first + 1] side by
  // side (pair); carry: the pair's cells are the previous pair's parents, lane for lane.
  struct Step {
    int first;
    bool pair, carry;
  };
  // A pair's folds into its parents, lane by lane: s times D (xx, xy, yy) and r (x, y), s the
  // leaf's 1 / det, kept apart so that the next pair waits for s at its last multiply-add only.
  struct Fold {
    __m128d xx, xy, yy, rx, ry, s;
  };
  void pair_leaves();
  void fold_leaf(int i, const Eigen::ArrayXd& gxx, const Eigen::ArrayXd& gxy,
                 const Eigen::ArrayXd& gyy);
  Fold fold_pair(const Step& step, const Fold* in, bool out, const Eigen::ArrayXd& gxx,
                 const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy);

  bool usable_ = false;
  std::vector<Leaf> leaves_;  // in elimination order
  std::vector<Step> steps_;   // the leaves, one or two at a time
  std::vector<int> roots_;    // outline cells left with no edge: the last of each tree
  OutlineCycle cycle_;        // the core, if any
  Eigen::ArrayXd dxx_, dxy_, dyy_, rx_, ry_;    // the system as reduced by the eliminations
  std::vector<std::array<double, 3>> inverse_;  // each leaf's reduced block, inverted
};

}  // namespace animat
