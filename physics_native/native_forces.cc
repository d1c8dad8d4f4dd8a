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

// A spring's W lanes of geometry: end a to end b (u), length (u), 1 / length.
template <class T>
struct GeometryLanes {
  T *dx, *dy, *len, *inv_len;
  GeometryLanes at(std::size_t o) const { return {dx + o, dy + o, len + o, inv_len + o}; }
  operator GeometryLanes<const T>() const { return {dx, dy, len, inv_len}; }
};
using In2 = Vec2Lanes<const double>;
using Out2 = Vec2Lanes<double>;

// The kernels over the lanes of one item (W > 0: the lane count fixed at compile time).
template <int W>
inline void spring_lanes(int w, double k, double c, In2 pa, In2 pb, In2 va, In2 vb,
                         const double* rest, GeometryLanes<double> g, Out2 fa, Out2 fb) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const SpringTerms t = spring_terms(k, c, pa.x[l], pb.x[l], pa.y[l], pb.y[l], va.x[l], vb.x[l],
                                       va.y[l], vb.y[l], rest[l]);
    g.dx[l] = t.gx;
    g.dy[l] = t.gy;
    g.len[l] = t.len;
    g.inv_len[l] = t.inv_len;
    fa.x[l] += t.ex;
    fa.y[l] += t.ey;
    fb.x[l] -= t.ex;
    fb.y[l] -= t.ey;
  }
}

// The drag on one outline edge, added to both ends with its block, which is also the edge's.
template <int W>
inline void drag_lanes(int w, double dt, double dn, In2 va, In2 vb, GeometryLanes<const double> g,
                       Out2 fa, Out2 fb, Sym2Lanes<double> ga, Sym2Lanes<double> gb,
                       Sym2Lanes<double> edge) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const DragTerms t = drag_terms(dt, dn, va.x[l], vb.x[l], va.y[l], vb.y[l], g.dx[l], g.dy[l],
                                   g.len[l], g.inv_len[l]);
    edge.xx[l] = t.oxx;
    edge.xy[l] = t.oxy;
    edge.yy[l] = t.oyy;
    fa.x[l] += t.ox;
    fa.y[l] += t.oy;
    ga.xx[l] += t.oxx;
    ga.xy[l] += t.oxy;
    ga.yy[l] += t.oyy;
    fb.x[l] += t.ox;
    fb.y[l] += t.oy;
    gb.xx[l] += t.oxx;
    gb.xy[l] += t.oxy;
    gb.yy[l] += t.oyy;
  }
}

// Developmental drag on one cell (as add_development_drag): F = -d_dev |v| v and its block.
template <int W>
inline void development_lanes(int w, double d, In2 v, Out2 f, Sym2Lanes<double> g) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double vx = v.x[l], vy = v.y[l];
    const double speed = std::sqrt(vx * vx + vy * vy);
    f.x[l] = 0.0 - d * speed * vx;
    f.y[l] = 0.0 - d * speed * vy;
    // d(|v| v)/dv = |v| I + v v^T / |v|
    const double inv = speed > 0.0 ? d / speed : 0.0, own = speed > 0.0 ? d * speed : 0.0;
    g.xx[l] += own + inv * vx * vx;
    g.xy[l] += inv * vx * vy;
    g.yy[l] += own + inv * vy * vy;
  }
}

// One chamber edge from cell i to j: twice the chamber's area and the sum of L_rest / L0.
template <int W>
inline void area_lanes(int w, double inv0, In2 pi, In2 pj, const double* rest, double* twice,
                       double* ratio) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    twice[l] += pi.x[l] * pj.y[l] - pj.x[l] * pi.y[l];
    ratio[l] += rest[l] * inv0;
  }
}

template <int W>
inline void push_lanes(int w, const double* pressure, In2 pi, In2 pj, Out2 fi, Out2 fj) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double pr = pressure[l];
    const double fx = pr * (pj.y[l] - pi.y[l]), fy = -pr * (pj.x[l] - pi.x[l]);
    fi.x[l] += fx;
    fi.y[l] += fy;
    fj.x[l] += fx;
    fj.y[l] += fy;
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
      const double* aa = act.data() + a_[e] * w;
      const double* ab = act.data() + b_[e] * w;
      double* r = rest_.data() + e * w;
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
  const In2 pos{s.x.data(), s.y.data()}, vel{s.vx.data(), s.vy.data()};
  const GeometryLanes<double> geo{dx_.data(), dy_.data(), len_.data(), inv_len_.data()};
  const Out2 spring{sfx_.data(), sfy_.data()}, drag{dfx_.data(), dfy_.data()};
  const Sym2Lanes<double> jac{out.gxx.data(), out.gxy.data(), out.gyy.data()};
  const Sym2Lanes<double> edge{out.oxx.data(), out.oxy.data(), out.oyy.data()};
  // Springs: geometry and the damped Hooke force (as add_spring_forces), scattered at once.
  for (const int e : spring_order_) {
    const std::size_t ia = a_[e] * w, ib = b_[e] * w;
    spring_lanes<W>(w, k, c, pos.at(ia), pos.at(ib), vel.at(ia), vel.at(ib), rest_.data() + e * w,
                    geo.at(e * w), spring.at(ia), spring.at(ib));
  }
  // Quadratic fluid drag on the outline and its per-cell blocks (as add_fluid_drag).
  const double dt = p_.drag_tangential, dn = p_.drag_normal;
  for (const int q : outline_order_) {
    const int e = outline_[q];
    const std::size_t ia = a_[e] * w, ib = b_[e] * w;
    drag_lanes<W>(w, dt, dn, vel.at(ia), vel.at(ib), geo.at(e * w), drag.at(ia), drag.at(ib),
                  jac.at(ia), jac.at(ib), edge.at(q * w));
  }
  if (development_) {
    // Developmental drag on every cell, after the fluid drag's blocks (as the reference).
    const double d = p_.dev_drag;
    const Out2 dev{vfx_.data(), vfy_.data()};
    for (int i = 0; i < nc_; ++i) {
      const std::size_t o = std::size_t(i) * w;
      development_lanes<W>(w, d, vel.at(o), dev.at(o), jac.at(o));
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
  const In2 pos{s.x.data(), s.y.data()};
  zero(twice_);
  zero(ratio_sum_);
  for (const int q : area_order_) {
    const std::size_t ic = cc_[q] * w, ie = ce_[q] * w;
    area_lanes<W>(w, inv_rest0_[ce_[q]], pos.at(ci_[q] * w), pos.at(cj_[q] * w), rest_.data() + ie,
                  twice_.data() + ic, ratio_sum_.data() + ic);
  }
  const double kp = p_.pressure_k;
  for (int ch = 0; ch < nch_; ++ch) {
    const double inv_count = inv_count_[ch], area0 = area0_[ch];
    double* pressure = pressure_.data() + ch * w;
    const double* twice = twice_.data() + ch * w;
    const double* ratio = ratio_sum_.data() + ch * w;
#pragma omp simd
    for (int l = 0; l < w; ++l) {
      const double scale = ratio[l] * inv_count;
      const double target = area0 * scale * scale;
      pressure[l] = 0.5 * kp * (target - 0.5 * twice[l]) / target;
    }
  }
  const Out2 push{pfx_.data(), pfy_.data()};
  for (const int q : push_order_) {
    const std::size_t ii = ci_[q] * w, ij = cj_[q] * w;
    push_lanes<W>(w, pressure_.data() + cc_[q] * w, pos.at(ii), pos.at(ij), push.at(ii),
                  push.at(ij));
  }
}

void NativeForces::evaluate(const WorldState& s, WorldForces& out, LaneTarget target) {
  run_lanes(target, [&] { with_lane_count(w_, [&]<int W>() { evaluate_lanes<W>(s, out); }); });
}

}  // namespace animat
