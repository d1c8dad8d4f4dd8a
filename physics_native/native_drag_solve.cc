#include "physics_native/native_drag_solve.h"

#include <cmath>

namespace animat {

void DragSolver::resize(int n) {
  for (Eigen::ArrayXd* v : {&rx, &ry, &zx, &zy, &px, &py, &qx, &qy, &ixx, &ixy, &iyy})
    v->setZero(n);
}

// (ox, oy) = (I + hm G) (x, y)
void DragSolver::apply(double hm, const DragJacobian& jac, const ForceWorkspace& ws,
                       const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd& ox,
                       Eigen::ArrayXd& oy) const {
  ox = x + hm * (jac.xx * x + jac.xy * y);
  oy = y + hm * (jac.xy * x + jac.yy * y);
  for (std::size_t k = 0; k < ws.outline.size(); ++k) {
    const int a = ws.a[ws.outline[k]], b = ws.b[ws.outline[k]];
    const double gxx = hm * ws.oxx[k], gxy = hm * ws.oxy[k], gyy = hm * ws.oyy[k];
    ox[a] += gxx * x[b] + gxy * y[b];
    oy[a] += gxy * x[b] + gyy * y[b];
    ox[b] += gxx * x[a] + gxy * y[a];
    oy[b] += gxy * x[a] + gyy * y[a];
  }
}

// (ox, oy) = (I + hm D)^-1 (x, y), D the per-cell diagonal blocks.
void DragSolver::precondition(const Eigen::ArrayXd& x, const Eigen::ArrayXd& y, Eigen::ArrayXd& ox,
                              Eigen::ArrayXd& oy) const {
  ox = ixx * x + ixy * y;
  oy = ixy * x + iyy * y;
}

void DragSolver::solve(double hm, const DragJacobian& jac, const ForceWorkspace& ws,
                       const ForceBuffer& force, const DragSolveParams& p, Eigen::ArrayXd& dvx,
                       Eigen::ArrayXd& dvy) {
  // Right-hand side in (px, py) for the first preconditioning; the diagonal solution is the start.
  // Inverse 2x2 blocks: [a b; b d]^-1 = [d -b; -b a] / (a d - b^2).
  for (Eigen::Index i = 0; i < ixx.size(); ++i) {
    const double a = 1.0 + hm * jac.xx[i], b = hm * jac.xy[i], d = 1.0 + hm * jac.yy[i];
    const double inv_det = 1.0 / (a * d - b * b);
    ixx[i] = inv_det * d;
    ixy[i] = -inv_det * b;
    iyy[i] = inv_det * a;
  }
  px = hm * force.fx;
  py = hm * force.fy;
  precondition(px, py, dvx, dvy);
  last_iterations = 0;
  if (p.mode == DragImplicit::kCellBlocks || ws.outline.empty()) return;

  const double rhs2 = (px.square() + py.square()).sum();
  apply(hm, jac, ws, dvx, dvy, qx, qy);
  rx = px - qx;
  ry = py - qy;
  precondition(rx, ry, zx, zy);
  px = zx;
  py = zy;
  double rz = (rx * zx + ry * zy).sum();
  const double stop2 = p.tolerance * p.tolerance * rhs2;
  for (int it = 0; it < p.max_iterations; ++it) {
    if ((rx.square() + ry.square()).sum() <= stop2) break;
    apply(hm, jac, ws, px, py, qx, qy);
    const double alpha = rz / (px * qx + py * qy).sum();
    dvx += alpha * px;
    dvy += alpha * py;
    rx -= alpha * qx;
    ry -= alpha * qy;
    precondition(rx, ry, zx, zy);
    const double rz_next = (rx * zx + ry * zy).sum();
    px = zx + (rz_next / rz) * px;
    py = zy + (rz_next / rz) * py;
    rz = rz_next;
    last_iterations = it + 1;
  }
}

}  // namespace animat
