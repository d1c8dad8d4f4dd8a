#include "physics_native/native_forces.h"

#include <cmath>

namespace animat {
namespace {

// Per-spring kernels with restrict parameters (GCC honours restrict on parameters), so they
// vectorise with gathers from the cell arrays.
struct CellArrays {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict vx;
  const double* __restrict vy;
};

// Spring force on end a (end b gets the opposite), and the symmetric force on both ends from
// pressure and fluid drag, with the drag's Jacobian block.
void spring_kernel(int ns, const int* __restrict a, const int* __restrict b, CellArrays c,
                   const double* __restrict rest, const double* __restrict drag_t,
                   const double* __restrict drag_n, const int* __restrict left,
                   const int* __restrict right, const double* __restrict pressure, double k,
                   double damping, double* __restrict sx, double* __restrict sy,
                   double* __restrict px, double* __restrict py, double* __restrict gxx,
                   double* __restrict gxy, double* __restrict gyy) {
  for (int e = 0; e < ns; ++e) {
    const int i = a[e], j = b[e];
    const double dx = c.x[j] - c.x[i], dy = c.y[j] - c.y[i];
    const double len = std::sqrt(dx * dx + dy * dy);
    const double inv = len > 0.0 ? 1.0 / len : 0.0;
    const double tx = dx * inv, ty = dy * inv;
    // Springs: inv = 0 gives a zero-length spring no direction and so no force.
    const double rel = (c.vx[j] - c.vx[i]) * tx + (c.vy[j] - c.vy[i]) * ty;
    const double f = k * (len - rest[e]) + damping * rel;
    sx[e] = f * tx;
    sy[e] = f * ty;
    // Fluid drag on the mean velocity; drag_t = drag_n = 0 off the outline.
    const double vx = 0.5 * (c.vx[i] + c.vx[j]), vy = 0.5 * (c.vy[i] + c.vy[j]);
    const double vt = vx * tx + vy * ty, vn = -vx * ty + vy * tx;
    const double gt = 0.5 * len * drag_t[e] * std::abs(vt);
    const double gn = 0.5 * len * drag_n[e] * std::abs(vn);
    // Chamber pressure: (p_left - p_right) along (dy, -dx), the left chamber's outward side.
    const double dp = pressure[left[e]] - pressure[right[e]];
    px[e] = dp * dy - (gt * vt * tx - gn * vn * ty);
    py[e] = -dp * dx - (gt * vt * ty + gn * vn * tx);
    gxx[e] = gt * tx * tx + gn * ty * ty;
    gxy[e] = (gt - gn) * tx * ty;
    gyy[e] = gt * ty * ty + gn * tx * tx;
  }
}

void chamber_edge_kernel(int nk, const int* __restrict ci, const int* __restrict cj,
                         const int* __restrict ce, const double* __restrict x,
                         const double* __restrict y, const double* __restrict rest,
                         const double* __restrict inv_rest0, double* __restrict cross,
                         double* __restrict ratio) {
  for (int k = 0; k < nk; ++k) {
    cross[k] = x[ci[k]] * y[cj[k]] - x[cj[k]] * y[ci[k]];
    ratio[k] = rest[ce[k]] * inv_rest0[ce[k]];
  }
}

}  // namespace

void NativeForces::prepare(const BodyScene& scene, const PhysicsParams& p) {
  p_ = p;
  development_ = scene.development;
  num_cells_ = scene.num_cells;
  num_springs_ = scene.num_springs();
  num_chambers_ = development_ ? 0 : scene.num_chambers();
  ws_.prepare(scene);
  drag_t_.setZero(num_springs_);
  drag_n_.setZero(num_springs_);
  for (int e : scene.outline) {
    drag_t_[e] = p.drag_tangential;
    drag_n_[e] = p.drag_normal;
  }
  inv_rest0_ = ws_.inv_rest0;
  left_.assign(num_springs_, num_chambers_);
  right_.assign(num_springs_, num_chambers_);
  chamber_start_.assign(1, 0);
  ci_.clear();
  cj_.clear();
  ce_.clear();
  for (int c = 0; c < num_chambers_; ++c) {
    const int begin = scene.chamber_start[c], end = scene.chamber_start[c + 1];
    for (int k = begin; k < end; ++k) {
      const int i = scene.chamber_cells[k], j = scene.chamber_cells[k + 1 < end ? k + 1 : begin];
      const int e = scene.chamber_edges[k];
      (scene.springs[e].a == i ? left_ : right_)[e] = c;  // the loop runs a -> b: c is on its left
      ci_.push_back(i);
      cj_.push_back(j);
      ce_.push_back(e);
    }
    chamber_start_.push_back(static_cast<int>(ci_.size()));
  }
  cross_.setZero(static_cast<int>(ci_.size()));
  ratio_.setZero(static_cast<int>(ci_.size()));
  inv_count_ = ws_.inv_count;
  area0_ = ws_.area0;
  pressure_.setZero(num_chambers_ + 1);  // the last entry, 0, stands for "no chamber"
  for (Eigen::ArrayXd* v : {&sx_, &sy_, &px_, &py_, &gxx_, &gxy_, &gyy_}) v->setZero(num_springs_);
}

void NativeForces::evaluate(const BodyState& s, std::span<const double> rest, ForceBuffer& total,
                            DragJacobian* jac) {
  // Chamber pressures: p/2 = k_p (A0 s^2 - A) / (2 A0 s^2), s the mean L_rest / L0.
  const int nk = static_cast<int>(ci_.size());
  chamber_edge_kernel(nk, ci_.data(), cj_.data(), ce_.data(), s.x.data(), s.y.data(), rest.data(),
                      inv_rest0_.data(), cross_.data(), ratio_.data());
  for (int c = 0; c < num_chambers_; ++c) {
    double twice = 0.0, ratio = 0.0;
    for (int k = chamber_start_[c]; k < chamber_start_[c + 1]; ++k) {
      twice += cross_[k];
      ratio += ratio_[k];
    }
    const double scale = ratio * inv_count_[c];
    const double target = area0_[c] * scale * scale;
    pressure_[c] = 0.5 * p_.pressure_k * (target - 0.5 * twice) / target;
  }

  spring_kernel(num_springs_, ws_.a.data(), ws_.b.data(),
                {s.x.data(), s.y.data(), s.vx.data(), s.vy.data()}, rest.data(), drag_t_.data(),
                drag_n_.data(), left_.data(), right_.data(), pressure_.data(), p_.spring_k,
                p_.spring_c, sx_.data(), sy_.data(), px_.data(), py_.data(), gxx_.data(),
                gxy_.data(), gyy_.data());

  total.fx.setZero();
  total.fy.setZero();
  for (int e = 0; e < num_springs_; ++e) {
    const int i = ws_.a[e], j = ws_.b[e];
    total.fx[i] += px_[e] + sx_[e];
    total.fy[i] += py_[e] + sy_[e];
    total.fx[j] += px_[e] - sx_[e];
    total.fy[j] += py_[e] - sy_[e];
  }
  if (jac) jac->zero();
  // The coupled drag solve reads the per-outline-edge blocks.
  for (std::size_t k = 0; k < ws_.outline.size(); ++k) {
    const int e = ws_.outline[k];
    ws_.oxx[k] = gxx_[e];
    ws_.oxy[k] = gxy_[e];
    ws_.oyy[k] = gyy_[e];
    if (!jac) continue;
    for (int c : {ws_.a[e], ws_.b[e]}) {
      jac->xx[c] += gxx_[e];
      jac->xy[c] += gxy_[e];
      jac->yy[c] += gyy_[e];
    }
  }
  if (development_) add_development_drag(p_, s, total, jac);
}

}  // namespace animat
