// The implicit part of the semi-implicit Euler step: solves (I + h/m G) dv = h/m F, where G is
// the Jacobian -dF/dv of the quadratic drags. Each outline edge's drag acts on the mean velocity
// of its two ends, so G couples them: blocks G_e at (a,a), (a,b), (b,a), (b,b). Solving with the
// coupling keeps the step accurate when h G is large (the overdamped limit); keeping only the
// diagonal blocks is cheaper but drifts (measured in README.md). An outline with at most one
// cycle (a ring, a line, a ring with tails) is solved directly; any other by
// block-Jacobi-preconditioned conjugate gradients.
#pragma once

#include <Eigen/Core>

#include "engine/model/force_laws.h"
#include "physics_native/native_outline_solve.h"

namespace animat {

// Work vectors for the solve, sized once per scene.
struct DragSolver {
  Eigen::ArrayXd rx, ry, zx, zy, px, py, qx, qy;
  Eigen::ArrayXd axx, axy, ayy;  // I + hm D of every cell (its own 2x2 block), once per solve
  Eigen::ArrayXd ixx, ixy, iyy;  // (I + hm D)^-1
  Eigen::ArrayXd gxx, gxy, gyy;  // hm G_e of every outline edge (the coupling)
  OutlineElimination direct;     // direct solve when the outline has at most one cycle
  int last_iterations = 0;       // conjugate-gradient iterations of the last solve (0: direct)

  // Sizes the work vectors and prepares the direct solve; called with every new scene.
  void prepare(const ForceWorkspace& ws, int n);
  // dv = (I + hm G)^-1 (hm F). jac holds the per-cell diagonal blocks; ws.oxx/oxy/oyy the
  // per-outline-edge blocks (the coupling). No allocation. assemble, then solve_assembled.
  void solve(double hm, const DragJacobian& jac, const ForceWorkspace& ws, const ForceBuffer& force,
             const DragSolveParams& p, Eigen::ArrayXd& dvx, Eigen::ArrayXd& dvy);
  // The system: a = I + hm D and its inverse i, p = hm F, g = hm G_e per outline edge, and
  // dv = a^-1 p (each cell's own block only). The native lanes fill the same fields directly.
  void assemble(double hm, const DragJacobian& jac, const ForceWorkspace& ws,
                const ForceBuffer& force, Eigen::ArrayXd& dvx, Eigen::ArrayXd& dvy);
  // The coupled solution from an assembled system (dv holding its cell-block solution), unless
  // p.mode is DragImplicit::kCellBlocks.
  void solve_assembled(const ForceWorkspace& ws, const DragSolveParams& p, Eigen::ArrayXd& dvx,
                       Eigen::ArrayXd& dvy);

 private:
  void apply(const ForceWorkspace& ws, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
             Eigen::ArrayXd& ox, Eigen::ArrayXd& oy) const;
  void precondition(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd& ox,
                    Eigen::ArrayXd& oy) const;
};

}  // namespace animat
