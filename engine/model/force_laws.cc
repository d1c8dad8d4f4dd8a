#include "engine/model/force_laws.h"

#include <cmath>

namespace animat {
void ForceWorkspace::prepare(const BodyScene& scene) {
  const int ns = scene.num_springs();
  a.resize(ns);
  b.resize(ns);
  for (int e = 0; e < ns; ++e) {
    a[e] = scene.springs[e].a;
    b[e] = scene.springs[e].b;
  }
  for (Eigen::ArrayXd* v : {&dx, &dy, &len, &inv_len, &ex, &ey}) v->setZero(ns);
  outline = scene.outline;
  for (Eigen::ArrayXd* v : {&ox, &oy, &oxx, &oxy, &oyy})
    v->setZero(static_cast<int>(outline.size()));
  ci.clear();
  cj.clear();
  ce.clear();
  cc.clear();
  for (int c = 0; c < scene.num_chambers(); ++c) {
    const int begin = scene.chamber_start[c], end = scene.chamber_start[c + 1];
    for (int k = begin; k < end; ++k) {
      ci.push_back(scene.chamber_cells[k]);
      cj.push_back(scene.chamber_cells[k + 1 < end ? k + 1 : begin]);
      ce.push_back(scene.chamber_edges[k]);
      cc.push_back(c);
    }
  }
  inv_rest0.resize(ns);
  for (int e = 0; e < ns; ++e) inv_rest0[e] = scene.rest0[e] > 0 ? 1.0 / scene.rest0[e] : 0.0;
  const int nc = scene.num_chambers();
  inv_count.resize(nc);
  area0.resize(nc);
  for (int c = 0; c < nc; ++c) {
    inv_count[c] = 1.0 / (scene.chamber_start[c + 1] - scene.chamber_start[c]);
    area0[c] = scene.chamber_area0[c];
  }
  for (Eigen::ArrayXd* v : {&twice_area, &ratio_sum, &pressure}) v->setZero(nc);
}

namespace {

// The per-edge loops take restrict pointer parameters (GCC honours restrict on parameters) so
// that they vectorise: gathers from the cell arrays, vector sqrt and division. Scattering into
// cells stays a separate scalar loop.
void edge_geometry(int ns, const int* __restrict a, const int* __restrict b,
                   const double* __restrict x, const double* __restrict y, double* __restrict dx,
                   double* __restrict dy, double* __restrict len, double* __restrict inv_len) {
  for (int e = 0; e < ns; ++e) {
    const double ex = x[b[e]] - x[a[e]], ey = y[b[e]] - y[a[e]];
    const double l = std::sqrt(ex * ex + ey * ey);
    dx[e] = ex;
    dy[e] = ey;
    len[e] = l;
    inv_len[e] = l > 0.0 ? 1.0 / l : 0.0;
  }
}

}  // namespace

void update_edge_geometry(const BodyState& s, ForceWorkspace& ws) {
  edge_geometry(static_cast<int>(ws.a.size()), ws.a.data(), ws.b.data(), s.x.data(), s.y.data(),
                ws.dx.data(), ws.dy.data(), ws.len.data(), ws.inv_len.data());
}

void add_spring_forces(std::span<const double> rest, const PhysicsParams& p, const BodyState& s,
                       ForceWorkspace& ws, ForceBuffer& out) {
  const int ns = static_cast<int>(ws.a.size());
  for (int e = 0; e < ns; ++e) {
    const int a = ws.a[e], b = ws.b[e];
    const double ux = ws.dx[e] * ws.inv_len[e], uy = ws.dy[e] * ws.inv_len[e];
    const double rel = (s.vx[b] - s.vx[a]) * ux + (s.vy[b] - s.vy[a]) * uy;
    // inv_len = 0 makes a zero-length spring's force direction, and so its force, zero.
    const double f = p.spring_k * (ws.len[e] - rest[e]) + p.spring_c * rel;
    ws.ex[e] = f * ux;
    ws.ey[e] = f * uy;
  }
  for (int e = 0; e < ns; ++e) {
    out.fx[ws.a[e]] += ws.ex[e];
    out.fy[ws.a[e]] += ws.ey[e];
    out.fx[ws.b[e]] -= ws.ex[e];
    out.fy[ws.b[e]] -= ws.ey[e];
  }
}

void add_fluid_drag(const PhysicsParams& p, const BodyState& s, ForceWorkspace& ws,
                    ForceBuffer& out, DragJacobian* jac) {
  const int no = static_cast<int>(ws.outline.size());
  for (int k = 0; k < no; ++k) {
    const int e = ws.outline[k];
    const int a = ws.a[e], b = ws.b[e];
    const double len = ws.len[e];
    const double tx = ws.dx[e] * ws.inv_len[e], ty = ws.dy[e] * ws.inv_len[e];  // normal: (-ty, tx)
    const double vx = 0.5 * (s.vx[a] + s.vx[b]), vy = 0.5 * (s.vy[a] + s.vy[b]);
    const double vt = vx * tx + vy * ty;
    const double vn = -vx * ty + vy * tx;
    // Half of L d |v| on each end: both the force factor and the Jacobian block.
    const double gt = 0.5 * len * p.drag_tangential * std::abs(vt);
    const double gn = 0.5 * len * p.drag_normal * std::abs(vn);
    ws.ox[k] = -(gt * vt * tx - gn * vn * ty);
    ws.oy[k] = -(gt * vt * ty + gn * vn * tx);
    ws.oxx[k] = gt * tx * tx + gn * ty * ty;
    ws.oxy[k] = (gt - gn) * tx * ty;
    ws.oyy[k] = gt * ty * ty + gn * tx * tx;
  }
  for (int k = 0; k < no; ++k) {
    for (int c : {ws.a[ws.outline[k]], ws.b[ws.outline[k]]}) {
      out.fx[c] += ws.ox[k];
      out.fy[c] += ws.oy[k];
      if (!jac) continue;
      jac->xx[c] += ws.oxx[k];
      jac->xy[c] += ws.oxy[k];
      jac->yy[c] += ws.oyy[k];
    }
  }
}

void add_development_drag(const PhysicsParams& p, const BodyState& s, ForceBuffer& out,
                          DragJacobian* jac) {
  for (int i = 0; i < s.num_cells(); ++i) {
    const double speed = std::sqrt(s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i]);
    out.fx[i] -= p.dev_drag * speed * s.vx[i];
    out.fy[i] -= p.dev_drag * speed * s.vy[i];
    if (jac && speed > 0.0) {
      // d(|v| v)/dv = |v| I + v v^T / |v|
      const double inv = p.dev_drag / speed;
      jac->xx[i] += p.dev_drag * speed + inv * s.vx[i] * s.vx[i];
      jac->xy[i] += inv * s.vx[i] * s.vy[i];
      jac->yy[i] += p.dev_drag * speed + inv * s.vy[i] * s.vy[i];
    }
  }
}

double chamber_area(const BodyScene& scene, int c, const Eigen::ArrayXd& x,
                    const Eigen::ArrayXd& y) {
  const int begin = scene.chamber_start[c], end = scene.chamber_start[c + 1];
  double twice = 0.0;
  for (int k = begin; k < end; ++k) {
    const int i = scene.chamber_cells[k];
    const int j = scene.chamber_cells[k + 1 < end ? k + 1 : begin];
    twice += x[i] * y[j] - x[j] * y[i];
  }
  return 0.5 * twice;
}

void add_chamber_pressure(std::span<const double> rest, const PhysicsParams& p, const BodyState& s,
                          ForceWorkspace& ws, ForceBuffer& out) {
  const int nk = static_cast<int>(ws.ci.size());
  ws.twice_area.setZero();
  ws.ratio_sum.setZero();
  for (int k = 0; k < nk; ++k) {
    const int i = ws.ci[k], j = ws.cj[k], c = ws.cc[k];
    ws.twice_area[c] += s.x[i] * s.y[j] - s.x[j] * s.y[i];
    ws.ratio_sum[c] += rest[ws.ce[k]] * ws.inv_rest0[ws.ce[k]];
  }
  // A_target = A0 s^2 with s the mean ratio; halved because each edge's push is split in two.
  const Eigen::ArrayXd::Index nc = ws.pressure.size();
  for (Eigen::Index c = 0; c < nc; ++c) {
    const double scale = ws.ratio_sum[c] * ws.inv_count[c];
    const double target = ws.area0[c] * scale * scale;
    ws.pressure[c] = 0.5 * p.pressure_k * (target - 0.5 * ws.twice_area[c]) / target;
  }
  // For a counter-clockwise loop, L n_out of edge i->j is (dy, -dx).
  for (int k = 0; k < nk; ++k) {
    const int i = ws.ci[k], j = ws.cj[k];
    const double pr = ws.pressure[ws.cc[k]];
    const double fx = pr * (s.y[j] - s.y[i]), fy = -pr * (s.x[j] - s.x[i]);
    out.fx[i] += fx;
    out.fy[i] += fy;
    out.fx[j] += fx;
    out.fy[j] += fy;
  }
}

void actuated_rest_lengths(std::span<const Edge> springs, std::span<const double> rest0,
                           std::span<const double> act, double actuation_max,
                           std::span<double> rest) {
  for (std::size_t e = 0; e < springs.size(); ++e)
    rest[e] = (1.0 + actuation_max * (act[springs[e].a] + act[springs[e].b])) * rest0[e];
}

}  // namespace animat
