#include "physics_native/native_forces.h"

#include <algorithm>
#include <cmath>

#include "base/lane_dispatch.h"

namespace animat {
namespace {

void zero(std::vector<double>& v) {
  std::fill(v.begin(), v.end(), 0.0);
}

// The terms of one spring and one outline edge, shared by the loop over lanes (a batch) and the
// loop over items (one body), so both compute them with the same operations.
struct SpringTerms {
  double gx, gy, len, inv_len, ex, ey;  // end a to end b (u), 1/length, force on end a
};

inline SpringTerms spring_terms(double k, double c, double xa, double xb, double ya, double yb,
                                double vxa, double vxb, double vya, double vyb, double rest) {
  const double gx = xb - xa, gy = yb - ya;
  const double L = std::sqrt(gx * gx + gy * gy);
  const double inv = L > 0.0 ? 1.0 / L : 0.0;
  const double ux = gx * inv, uy = gy * inv;
  const double rel = (vxb - vxa) * ux + (vyb - vya) * uy;
  const double f = k * (L - rest) + c * rel;
  return {gx, gy, L, inv, f * ux, f * uy};
}

struct DragTerms {
  double ox, oy, oxx, oxy, oyy;  // the force on each end, and the edge's block G_e
};

inline DragTerms drag_terms(double dt, double dn, double vxa, double vxb, double vya, double vyb,
                            double dx, double dy, double len, double inv_len) {
  const double tx = dx * inv_len, ty = dy * inv_len;
  const double vx = 0.5 * (vxa + vxb), vy = 0.5 * (vya + vyb);
  const double vt = vx * tx + vy * ty;
  const double vn = -vx * ty + vy * tx;
  const double gt = 0.5 * len * dt * std::abs(vt);
  const double gn = 0.5 * len * dn * std::abs(vn);
  return {-(gt * vt * tx - gn * vn * ty), -(gt * vt * ty + gn * vn * tx),
          gt * tx * tx + gn * ty * ty, (gt - gn) * tx * ty, gt * ty * ty + gn * tx * tx};
}

// The loops over the lanes of one item take restrict pointer parameters, which GCC honours (it
// does not for local pointers), so that they vectorise.
template <int W>
inline void spring_lanes(int w, double k, double c, const double* __restrict xa,
                         const double* __restrict xb, const double* __restrict ya,
                         const double* __restrict yb, const double* __restrict vxa,
                         const double* __restrict vxb, const double* __restrict vya,
                         const double* __restrict vyb, const double* __restrict rest,
                         double* __restrict dx, double* __restrict dy, double* __restrict len,
                         double* __restrict inv_len, double* __restrict fxa, double* __restrict fya,
                         double* __restrict fxb, double* __restrict fyb) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const SpringTerms t =
        spring_terms(k, c, xa[l], xb[l], ya[l], yb[l], vxa[l], vxb[l], vya[l], vyb[l], rest[l]);
    dx[l] = t.gx;
    dy[l] = t.gy;
    len[l] = t.len;
    inv_len[l] = t.inv_len;
    fxa[l] += t.ex;
    fya[l] += t.ey;
    fxb[l] -= t.ex;
    fyb[l] -= t.ey;
  }
}

template <int W>
inline void drag_lanes(int w, double dt, double dn, const double* __restrict vxa,
                       const double* __restrict vxb, const double* __restrict vya,
                       const double* __restrict vyb, const double* __restrict dx,
                       const double* __restrict dy, const double* __restrict len,
                       const double* __restrict inv_len, double* __restrict fxa,
                       double* __restrict fya, double* __restrict fxb, double* __restrict fyb,
                       double* __restrict gxxa, double* __restrict gxya, double* __restrict gyya,
                       double* __restrict gxxb, double* __restrict gxyb, double* __restrict gyyb,
                       double* __restrict exx, double* __restrict exy, double* __restrict eyy) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const DragTerms t =
        drag_terms(dt, dn, vxa[l], vxb[l], vya[l], vyb[l], dx[l], dy[l], len[l], inv_len[l]);
    exx[l] = t.oxx;
    exy[l] = t.oxy;
    eyy[l] = t.oyy;
    fxa[l] += t.ox;
    fya[l] += t.oy;
    gxxa[l] += t.oxx;
    gxya[l] += t.oxy;
    gyya[l] += t.oyy;
    fxb[l] += t.ox;
    fyb[l] += t.oy;
    gxxb[l] += t.oxx;
    gxyb[l] += t.oxy;
    gyyb[l] += t.oyy;
  }
}

// Developmental drag on one cell (as add_development_drag): F = -d_dev |v| v and its block.
template <int W>
inline void development_lanes(int w, double d, const double* __restrict vx,
                              const double* __restrict vy, double* __restrict fx,
                              double* __restrict fy, double* __restrict gxx, double* __restrict gxy,
                              double* __restrict gyy) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double speed = std::sqrt(vx[l] * vx[l] + vy[l] * vy[l]);
    fx[l] = 0.0 - d * speed * vx[l];
    fy[l] = 0.0 - d * speed * vy[l];
    // d(|v| v)/dv = |v| I + v v^T / |v|
    const double inv = speed > 0.0 ? d / speed : 0.0, own = speed > 0.0 ? d * speed : 0.0;
    gxx[l] += own + inv * vx[l] * vx[l];
    gxy[l] += inv * vx[l] * vy[l];
    gyy[l] += own + inv * vy[l] * vy[l];
  }
}

template <int W>
inline void area_lanes(int w, double inv0, const double* __restrict xi, const double* __restrict yi,
                       const double* __restrict xj, const double* __restrict yj,
                       const double* __restrict rest, double* __restrict twice,
                       double* __restrict ratio) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    twice[l] += xi[l] * yj[l] - xj[l] * yi[l];
    ratio[l] += rest[l] * inv0;
  }
}

template <int W>
inline void push_lanes(int w, const double* __restrict pressure, const double* __restrict xi,
                       const double* __restrict yi, const double* __restrict xj,
                       const double* __restrict yj, double* __restrict fxi, double* __restrict fyi,
                       double* __restrict fxj, double* __restrict fyj) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double pr = pressure[l];
    const double fx = pr * (yj[l] - yi[l]), fy = -pr * (xj[l] - xi[l]);
    fxi[l] += fx;
    fyi[l] += fy;
    fxj[l] += fx;
    fyj[l] += fy;
  }
}

// An order of items (each adding into the accumulators of two keys: cells, or a chamber twice)
// in which an item shares no key with the two before it where it can, so that an addition
// does not wait for the store of the one before (store forwarding). The lowest such item first.
std::vector<int> spread_order(const std::vector<std::pair<int, int>>& keys) {
  const int n = static_cast<int>(keys.size());
  std::vector<int> order;
  std::vector<char> taken(n, 0);
  const auto clash = [&](int i, int j) {
    return keys[i].first == keys[j].first || keys[i].first == keys[j].second ||
           keys[i].second == keys[j].first || keys[i].second == keys[j].second;
  };
  for (int k = 0; k < n; ++k) {
    int pick = -1;
    for (int i = 0; i < n && pick < 0; ++i) {
      if (taken[i]) continue;
      bool ok = true;
      for (int back = 1; back <= 2 && back <= k; ++back) ok = ok && !clash(i, order[k - back]);
      if (ok) pick = i;
    }
    if (pick < 0)
      for (int i = 0; i < n && pick < 0; ++i)
        if (!taken[i]) pick = i;
    taken[pick] = 1;
    order.push_back(pick);
  }
  return order;
}

}  // namespace

void WorldState::resize(int cells, int width) {
  num_cells = cells;
  lanes = width;
  for (std::vector<double>* v : {&x, &y, &vx, &vy}) v->assign(std::size_t(cells) * width, 0.0);
}

void NativeForces::prepare(const BodyScene& scene, const PhysicsParams& p, int lanes) {
  p_ = p;
  development_ = scene.development;
  w_ = lanes;
  nc_ = scene.num_cells;
  ns_ = scene.num_springs();
  nch_ = scene.num_chambers();
  a_.resize(ns_);
  b_.resize(ns_);
  for (int e = 0; e < ns_; ++e) {
    a_[e] = scene.springs[e].a;
    b_[e] = scene.springs[e].b;
  }
  outline_ = scene.outline;
  rest0_ = scene.rest0;
  inv_rest0_.resize(ns_);
  for (int e = 0; e < ns_; ++e) inv_rest0_[e] = rest0_[e] > 0 ? 1.0 / rest0_[e] : 0.0;
  ci_.clear();
  cj_.clear();
  ce_.clear();
  cc_.clear();
  inv_count_.resize(nch_);
  area0_.resize(nch_);
  for (int c = 0; c < nch_; ++c) {
    const int begin = scene.chamber_start[c], end = scene.chamber_start[c + 1];
    for (int k = begin; k < end; ++k) {
      ci_.push_back(scene.chamber_cells[k]);
      cj_.push_back(scene.chamber_cells[k + 1 < end ? k + 1 : begin]);
      ce_.push_back(scene.chamber_edges[k]);
      cc_.push_back(c);
    }
    inv_count_[c] = 1.0 / (end - begin);
    area0_[c] = scene.chamber_area0[c];
  }
  const std::size_t sw = std::size_t(ns_) * w_, cw = std::size_t(nch_) * w_,
                    nw = std::size_t(nc_) * w_;
  for (std::vector<double>* v : {&dx_, &dy_, &len_, &inv_len_}) v->assign(sw, 0.0);
  rest_.assign(sw, 0.0);
  for (int e = 0; e < ns_; ++e)
    for (int l = 0; l < w_; ++l) rest_[e * w_ + l] = rest0_[e];
  for (std::vector<double>* v : {&twice_, &ratio_sum_, &pressure_}) v->assign(cw, 0.0);
  for (std::vector<double>* v : {&sfx_, &sfy_, &dfx_, &dfy_, &vfx_, &vfy_, &pfx_, &pfy_})
    v->assign(nw, 0.0);
  std::vector<std::pair<int, int>> keys;
  for (int e = 0; e < ns_; ++e) keys.push_back({a_[e], b_[e]});
  spring_order_ = spread_order(keys);
  keys.clear();
  for (int e : outline_) keys.push_back({a_[e], b_[e]});
  outline_order_ = spread_order(keys);
  keys.clear();
  for (int c : cc_) keys.push_back({c, c});
  area_order_ = spread_order(keys);
  keys.clear();
  for (std::size_t q = 0; q < ci_.size(); ++q) keys.push_back({ci_[q], cj_[q]});
  push_order_ = spread_order(keys);
}

void NativeForces::set_actuation(std::span<const double> act, LaneTarget target) {
  run_lanes(target, [&] {
    const int w = w_;
    for (int e = 0; e < ns_; ++e) {
      const double* __restrict aa = act.data() + a_[e] * w;
      const double* __restrict ab = act.data() + b_[e] * w;
      double* __restrict r = rest_.data() + e * w;
      const double l0 = rest0_[e], amax = p_.actuation_max;
#pragma omp simd
      for (int l = 0; l < w; ++l) r[l] = (1.0 + amax * (aa[l] + ab[l])) * l0;
    }
  });
}

void NativeForces::set_rest_lengths(int lane, std::span<const double> rest) {
  for (int e = 0; e < ns_; ++e) rest_[e * w_ + lane] = rest[e];
}

// The loops over lanes have a trip count fixed at compile time (W > 0) or the batch's width
// (W = 0): the same operations either way, so the same bits.
template <int W>
void NativeForces::evaluate_lanes(const WorldState& s, WorldForces& out) {
  const int w = W > 0 ? W : w_;
  const std::size_t nw = std::size_t(nc_) * w;
  if (out.fx.size() != nw)
    for (std::vector<double>* v : {&out.fx, &out.fy, &out.gxx, &out.gxy, &out.gyy})
      v->assign(nw, 0.0);
  const std::size_t ow = outline_.size() * w;
  if (out.oxx.size() != ow)
    for (std::vector<double>* v : {&out.oxx, &out.oxy, &out.oyy}) v->assign(ow, 0.0);
  for (std::vector<double>* v : {&sfx_, &sfy_, &dfx_, &dfy_, &out.gxx, &out.gxy, &out.gyy})
    zero(*v);
  const double k = p_.spring_k, c = p_.spring_c;
  const double* __restrict X = s.x.data();
  const double* __restrict Y = s.y.data();
  const double* __restrict VX = s.vx.data();
  const double* __restrict VY = s.vy.data();
  // Springs: geometry and the damped Hooke force (as add_spring_forces), scattered at once.
  for (const int e : spring_order_) {
    const int ia = a_[e] * w, ib = b_[e] * w, ie = e * w;
    spring_lanes<W>(w, k, c, X + ia, X + ib, Y + ia, Y + ib, VX + ia, VX + ib, VY + ia, VY + ib,
                    rest_.data() + ie, dx_.data() + ie, dy_.data() + ie, len_.data() + ie,
                    inv_len_.data() + ie, sfx_.data() + ia, sfy_.data() + ia, sfx_.data() + ib,
                    sfy_.data() + ib);
  }
  // Quadratic fluid drag on the outline and its per-cell blocks (as add_fluid_drag).
  const double dt = p_.drag_tangential, dn = p_.drag_normal;
  for (const int q : outline_order_) {
    const int e = outline_[q], ia = a_[e] * w, ib = b_[e] * w, ie = e * w;
    drag_lanes<W>(w, dt, dn, VX + ia, VX + ib, VY + ia, VY + ib, dx_.data() + ie, dy_.data() + ie,
                  len_.data() + ie, inv_len_.data() + ie, dfx_.data() + ia, dfy_.data() + ia,
                  dfx_.data() + ib, dfy_.data() + ib, out.gxx.data() + ia, out.gxy.data() + ia,
                  out.gyy.data() + ia, out.gxx.data() + ib, out.gxy.data() + ib,
                  out.gyy.data() + ib, out.oxx.data() + q * w, out.oxy.data() + q * w,
                  out.oyy.data() + q * w);
  }
  if (development_) {
    // Developmental drag on every cell, after the fluid drag's blocks (as the reference).
    const double d = p_.dev_drag;
    for (int i = 0; i < nc_; ++i) {
      const int o = i * w;
      development_lanes<W>(w, d, VX + o, VY + o, vfx_.data() + o, vfy_.data() + o,
                           out.gxx.data() + o, out.gxy.data() + o, out.gyy.data() + o);
    }
  } else {
    evaluate_pressure<W>(s);
  }
  // total = spring + drag + developmental drag + pressure (each 0 where the phase has none), as
  // the reference sums them.
#pragma omp simd
  for (std::size_t i = 0; i < nw; ++i) {
    out.fx[i] = sfx_[i] + dfx_[i] + vfx_[i] + pfx_[i];
    out.fy[i] = sfy_[i] + dfy_[i] + vfy_[i] + pfy_[i];
  }
}

// Chamber pressure (as add_chamber_pressure) into pfx_, pfy_.
template <int W>
void NativeForces::evaluate_pressure(const WorldState& s) {
  const int w = W > 0 ? W : w_;
  zero(pfx_);
  zero(pfy_);
  const double* __restrict X = s.x.data();
  const double* __restrict Y = s.y.data();
  zero(twice_);
  zero(ratio_sum_);
  for (const int q : area_order_) {
    const int ii = ci_[q] * w, ij = cj_[q] * w, ic = cc_[q] * w, ie = ce_[q] * w;
    area_lanes<W>(w, inv_rest0_[ce_[q]], X + ii, Y + ii, X + ij, Y + ij, rest_.data() + ie,
                  twice_.data() + ic, ratio_sum_.data() + ic);
  }
  const double kp = p_.pressure_k;
  for (int ch = 0; ch < nch_; ++ch) {
    const double inv_count = inv_count_[ch], area0 = area0_[ch];
    double* __restrict pressure = pressure_.data() + ch * w;
    const double* __restrict twice = twice_.data() + ch * w;
    const double* __restrict ratio = ratio_sum_.data() + ch * w;
#pragma omp simd
    for (int l = 0; l < w; ++l) {
      const double scale = ratio[l] * inv_count;
      const double target = area0 * scale * scale;
      pressure[l] = 0.5 * kp * (target - 0.5 * twice[l]) / target;
    }
  }
  for (const int q : push_order_) {
    const int ii = ci_[q] * w, ij = cj_[q] * w;
    push_lanes<W>(w, pressure_.data() + cc_[q] * w, X + ii, Y + ii, X + ij, Y + ij,
                  pfx_.data() + ii, pfy_.data() + ii, pfx_.data() + ij, pfy_.data() + ij);
  }
}

void NativeForces::evaluate(const WorldState& s, WorldForces& out, LaneTarget target) {
  run_lanes(target, [&] { with_lane_count(w_, [&]<int W>() { evaluate_lanes<W>(s, out); }); });
}

}  // namespace animat
