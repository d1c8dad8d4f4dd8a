#include "physics_native/native_drag_solve.h"

#include <cmath>

namespace animat {

void DragSolver::prepare(const ForceWorkspace& ws, int n) {
  direct.prepare(ws, n);
  for (Eigen::ArrayXd* v :
       {&rx, &ry, &zx, &zy, &px, &py, &qx, &qy, &axx, &axy, &ayy, &ixx, &ixy, &iyy})
    v->setZero(n);
  for (Eigen::ArrayXd* v : {&gxx, &gxy, &gyy})
    v->setZero(static_cast<Eigen::Index>(ws.outline.size()));
}

// (ox, oy) = (I + hm G) (x, y), from the blocks scaled once per solve.
void DragSolver::apply(const ForceWorkspace& ws, const Eigen::ArrayXd& x, const Eigen::ArrayXd& y,
                       Eigen::ArrayXd& ox, Eigen::ArrayXd& oy) const {
  ox = axx * x + axy * y;
  oy = axy * x + ayy * y;
  for (std::size_t k = 0; k < ws.outline.size(); ++k) {
    const int a = ws.a[ws.outline[k]], b = ws.b[ws.outline[k]];
    ox[a] += gxx[k] * x[b] + gxy[k] * y[b];
    oy[a] += gxy[k] * x[b] + gyy[k] * y[b];
    ox[b] += gxx[k] * x[a] + gxy[k] * y[a];
    oy[b] += gxy[k] * x[a] + gyy[k] * y[a];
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
  assemble(hm, jac, ws, force, dvx, dvy);
  solve_assembled(ws, p, dvx, dvy);
}

void DragSolver::assemble(double hm, const DragJacobian& jac, const ForceWorkspace& ws,
                          const ForceBuffer& force, Eigen::ArrayXd& dvx, Eigen::ArrayXd& dvy) {
  // Inverse 2x2 blocks: [a b; b d]^-1 = [d -b; -b a] / (a d - b^2).
  axx = 1.0 + hm * jac.xx;
  axy = hm * jac.xy;
  ayy = 1.0 + hm * jac.yy;
  zx = (axx * ayy - axy.square()).inverse();  // 1 / det, before zx is needed
  ixx = zx * ayy;
  ixy = -zx * axy;
  iyy = zx * axx;
  px = hm * force.fx;
  py = hm * force.fy;
  precondition(px, py, dvx, dvy);
  const auto no = static_cast<Eigen::Index>(ws.outline.size());
  if (gxx.size() != no) {  // only when the outline changes size (development)
    gxx.resize(no);
    gxy.resize(no);
    gyy.resize(no);
  }
  gxx = hm * ws.oxx;
  gxy = hm * ws.oxy;
  gyy = hm * ws.oyy;
}

// Right-hand side in (px, py); the cell-block solution in dv is the start.
void DragSolver::solve_assembled(const ForceWorkspace& ws, const DragSolveParams& p,
                                 Eigen::ArrayXd& dvx, Eigen::ArrayXd& dvy) {
  last_iterations = 0;
  if (p.mode == DragImplicit::kCellBlocks || ws.outline.empty()) return;
  if (direct.usable()) {
    direct.solve(axx, axy, ayy, gxx, gxy, gyy, px, py, dvx, dvy);
    return;
  }
  const double rhs2 = (px.square() + py.square()).sum();
  apply(ws, dvx, dvy, qx, qy);
  rx = px - qx;
  ry = py - qy;
  precondition(rx, ry, zx, zy);
  px = zx;
  py = zy;
  double rz = (rx * zx + ry * zy).sum();
  double rr = (rx.square() + ry.square()).sum();
  const double stop2 = p.tolerance * p.tolerance * rhs2;
  const Eigen::Index n = dvx.size();
  for (int it = 0; it < p.max_iterations && rr > stop2; ++it) {
    apply(ws, px, py, qx, qy);
    double pq = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) pq += px[i] * qx[i] + py[i] * qy[i];
    const double alpha = rz / pq;
    double rz_next = 0.0;
    rr = 0.0;
    for (Eigen::Index i = 0; i < n; ++i) {
      dvx[i] += alpha * px[i];
      dvy[i] += alpha * py[i];
      rx[i] -= alpha * qx[i];
      ry[i] -= alpha * qy[i];
      zx[i] = ixx[i] * rx[i] + ixy[i] * ry[i];
      zy[i] = ixy[i] * rx[i] + iyy[i] * ry[i];
      rz_next += rx[i] * zx[i] + ry[i] * zy[i];
      rr += rx[i] * rx[i] + ry[i] * ry[i];
    }
    const double beta = rz_next / rz;
    for (Eigen::Index i = 0; i < n; ++i) {
      px[i] = zx[i] + beta * px[i];
      py[i] = zy[i] + beta * py[i];
    }
    rz = rz_next;
    last_iterations = it + 1;
  }
}

}  // namespace animat
