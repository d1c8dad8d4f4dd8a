#include "physics_native/native_forces.h"

#include <algorithm>
#include <cmath>

#include "physics_native/native_gather.h"

namespace animat {
namespace {

// Per-spring kernels with restrict parameters (GCC honours restrict on parameters), so they
// vectorise with gathers from the cell arrays.
// Both ends' positions and velocities of every spring, gathered into contiguous arrays.
struct EndArrays {
  const double* __restrict xa;
  const double* __restrict ya;
  const double* __restrict vxa;
  const double* __restrict vya;
  const double* __restrict xb;
  const double* __restrict yb;
  const double* __restrict vxb;
  const double* __restrict vyb;
};

// Per spring: the spring force on end a (end b gets the opposite); the fluid drag on both ends
// (drag_t = drag_n = 0 off the outline) with its Jacobian block; the edge vector; and what the
// chambers on either side need: the cross product of the ends and L_rest / L0.
void spring_kernel(int ns, EndArrays c, const double* __restrict rest,
                   const double* __restrict inv_rest0, const double* __restrict drag_t,
                   const double* __restrict drag_n, double k, double damping, double* __restrict sx,
                   double* __restrict sy, double* __restrict fx, double* __restrict fy,
                   double* __restrict ex, double* __restrict ey, double* __restrict gxx,
                   double* __restrict gxy, double* __restrict gyy, double* __restrict cross,
                   double* __restrict ratio) {
  for (int e = 0; e < ns; ++e) {
    const double dx = c.xb[e] - c.xa[e], dy = c.yb[e] - c.ya[e];
    const double len = std::sqrt(dx * dx + dy * dy);
    const double inv = len > 0.0 ? 1.0 / len : 0.0;
    const double tx = dx * inv, ty = dy * inv;
    // Springs: inv = 0 gives a zero-length spring no direction and so no force.
    const double rel = (c.vxb[e] - c.vxa[e]) * tx + (c.vyb[e] - c.vya[e]) * ty;
    const double f = k * (len - rest[e]) + damping * rel;
    sx[e] = f * tx;
    sy[e] = f * ty;
    const double vx = 0.5 * (c.vxa[e] + c.vxb[e]), vy = 0.5 * (c.vya[e] + c.vyb[e]);
    const double vt = vx * tx + vy * ty, vn = -vx * ty + vy * tx;
    const double gt = 0.5 * len * drag_t[e] * std::abs(vt);
    const double gn = 0.5 * len * drag_n[e] * std::abs(vn);
    fx[e] = -(gt * vt * tx - gn * vn * ty);
    fy[e] = -(gt * vt * ty + gn * vn * tx);
    gxx[e] = gt * tx * tx + gn * ty * ty;
    gxy[e] = (gt - gn) * tx * ty;
    gyy[e] = gt * ty * ty + gn * tx * tx;
    ex[e] = dx;
    ey[e] = dy;
    cross[e] = c.xa[e] * c.yb[e] - c.xb[e] * c.ya[e];
    ratio[e] = rest[e] * inv_rest0[e];
  }
}

}  // namespace

void NativeForces::prepare(const BodyScene& scene, const PhysicsParams& p, ForcePath path) {
  p_ = p;
  rest_ = scene.rest0;
  springs_ = scene.springs;
  rest0_ = scene.rest0;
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
  const int padded = padded_springs(num_springs_);
  a_pad_.assign(padded, 0);
  b_pad_.assign(padded, 0);
  std::copy(ws_.a.begin(), ws_.a.end(), a_pad_.begin());
  std::copy(ws_.b.begin(), ws_.b.end(), b_pad_.begin());
  for (Eigen::ArrayXd* v : {&xa_, &ya_, &vxa_, &vya_, &xb_, &yb_, &vxb_, &vyb_}) v->setZero(padded);
  left_.assign(num_springs_, num_chambers_);
  right_.assign(num_springs_, num_chambers_);
  for (int c = 0; c < num_chambers_; ++c) {
    for (int k = scene.chamber_start[c]; k < scene.chamber_start[c + 1]; ++k) {
      const int e = scene.chamber_edges[k];
      // The counter-clockwise loop runs a -> b when the chamber is on the spring's left.
      (scene.springs[e].a == scene.chamber_cells[k] ? left_ : right_)[e] = c;
    }
  }
  inv_count_ = ws_.inv_count;
  area0_ = ws_.area0;
  // One entry more than chambers: index num_chambers_ stands for "no chamber" (pressure 0).
  for (Eigen::ArrayXd* v : {&twice_, &ratio_sum_, &pressure_}) v->setZero(num_chambers_ + 1);
  for (Eigen::ArrayXd* v :
       {&sx_, &sy_, &px_, &py_, &ex_, &ey_, &gxx_, &gxy_, &gyy_, &cross_, &ratio_})
    v->setZero(num_springs_);
#if defined(__AVX512F__)
  use_lanes_ = path == ForcePath::kFastest && SpringLanes::supports(scene);
  if (use_lanes_) lanes_.prepare(scene, p);
#else
  use_lanes_ = false;
  (void)path;
#endif
}

void NativeForces::set_rest_lengths(std::span<const double> rest) {
#if defined(__AVX512F__)
  if (use_lanes_) {
    lanes_.set_rest_lengths(rest);
    return;
  }
#endif
  std::copy(rest.begin(), rest.end(), rest_.begin());
}

void NativeForces::set_actuation(std::span<const double> act) {
#if defined(__AVX512F__)
  if (use_lanes_) {
    lanes_.set_actuation(act);
    return;
  }
#endif
  actuated_rest_lengths(springs_, rest0_, act, p_.actuation_max, rest_);
}

bool NativeForces::fuses_cell_block_step() const {
  return use_lanes_ && !development_ && p_.drag_solve.mode == DragImplicit::kCellBlocks;
}

void NativeForces::step_cell_blocks(BodyState& s, double h, double hm) {
#if defined(__AVX512F__)
  lanes_.step_cell_blocks(s, h, hm);
#else
  (void)s, (void)h, (void)hm;
#endif
}

void NativeForces::assemble(const BodyState& s, double hm, DragSolver& sys, Eigen::ArrayXd& dvx,
                            Eigen::ArrayXd& dvy) {
#if defined(__AVX512F__)
  lanes_.assemble(s, hm, sys, dvx, dvy);
#else
  (void)s, (void)hm, (void)sys, (void)dvx, (void)dvy;
#endif
}

void NativeForces::evaluate(const BodyState& s, ForceBuffer& total, DragJacobian* jac) {
#if defined(__AVX512F__)
  if (use_lanes_) {
    lanes_.evaluate(s, total, jac, ws_.oxx.data(), ws_.oxy.data(), ws_.oyy.data());
    if (development_) add_development_drag(p_, s, total, jac);
    return;
  }
#endif
  const std::span<const double> rest = rest_;
  const double* src[kGatherQuantities] = {s.x.data(), s.y.data(), s.vx.data(), s.vy.data()};
  double* at_a[kGatherQuantities] = {xa_.data(), ya_.data(), vxa_.data(), vya_.data()};
  double* at_b[kGatherQuantities] = {xb_.data(), yb_.data(), vxb_.data(), vyb_.data()};
  gather_ends(num_springs_, a_pad_.data(), b_pad_.data(), num_cells_, src, at_a, at_b);
  spring_kernel(num_springs_,
                {xa_.data(), ya_.data(), vxa_.data(), vya_.data(), xb_.data(), yb_.data(),
                 vxb_.data(), vyb_.data()},
                rest.data(), inv_rest0_.data(), drag_t_.data(), drag_n_.data(), p_.spring_k,
                p_.spring_c, sx_.data(), sy_.data(), px_.data(), py_.data(), ex_.data(), ey_.data(),
                gxx_.data(), gxy_.data(), gyy_.data(), cross_.data(), ratio_.data());

  // Chamber pressures from the springs on their sides: p/2 = k_p (A0 s^2 - A) / (2 A0 s^2), with
  // s the mean L_rest / L0 of the chamber's edges.
  if (num_chambers_ > 0) {
    twice_.setZero();
    ratio_sum_.setZero();
    for (int e = 0; e < num_springs_; ++e) {
      twice_[left_[e]] += cross_[e];
      twice_[right_[e]] -= cross_[e];
      ratio_sum_[left_[e]] += ratio_[e];
      ratio_sum_[right_[e]] += ratio_[e];
    }
    const int nc = num_chambers_;
    const auto scale = ratio_sum_.head(nc) * inv_count_;
    const auto target = area0_ * scale * scale;
    pressure_.head(nc) = (0.5 * p_.pressure_k) * (target - 0.5 * twice_.head(nc)) / target;
  }

  // Each end gets its spring force (opposite at b) plus the shared part: drag, and pressure
  // (p_left - p_right) along (dy, -dx), the left chamber's outward side.
  total.fx.setZero();
  total.fy.setZero();
  for (int e = 0; e < num_springs_; ++e) {
    const int i = ws_.a[e], j = ws_.b[e];
    const double dp = pressure_[left_[e]] - pressure_[right_[e]];
    const double shared_x = px_[e] + dp * ey_[e], shared_y = py_[e] - dp * ex_[e];
    total.fx[i] += shared_x + sx_[e];
    total.fy[i] += shared_y + sy_[e];
    total.fx[j] += shared_x - sx_[e];
    total.fy[j] += shared_y - sy_[e];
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
