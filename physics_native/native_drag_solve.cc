#include "physics_native/native_drag_solve.h"

#include <algorithm>

#include "base/lane_dispatch.h"

namespace animat {

void DragSolve::prepare(int num_cells, std::span<const int> ends_a, std::span<const int> ends_b) {
  n_ = num_cells;
  std::vector<int> pair(std::size_t(n_) * n_, -1);  // [lo * n + hi]
  std::vector<char> linked(std::size_t(n_) * n_, 0);
  const auto id = [&](int i, int j) -> int& {
    return pair[std::size_t(std::min(i, j)) * n_ + std::max(i, j)];
  };
  num_pairs_ = 0;
  edge_pair_.assign(ends_a.size(), -1);
  for (std::size_t q = 0; q < ends_a.size(); ++q) {
    const int a = ends_a[q], b = ends_b[q];
    if (a == b) continue;
    int& p = id(a, b);
    if (p < 0) p = num_pairs_++;
    edge_pair_[q] = p;
    linked[std::size_t(a) * n_ + b] = linked[std::size_t(b) * n_ + a] = 1;
  }
  num_edges_ = num_pairs_;
  pivots_.clear();
  nbs_.clear();
  ups_.clear();
  std::vector<char> done(n_, 0), touched(n_, 0);  // touched: a neighbour of the last pivot
  for (int step = 0; step < n_; ++step) {
    // Least degree first; among equals a cell the last pivot did not update, so that two
    // chains of eliminations (from both ends of a line, across a ring) interleave and the
    // processor overlaps their divisions.
    int best = -1, best_degree = 0;
    bool best_touched = true;
    for (int c = 0; c < n_; ++c) {
      if (done[c]) continue;
      int degree = 0;
      for (int j = 0; j < n_; ++j) degree += !done[j] && linked[std::size_t(c) * n_ + j];
      if (best < 0 || degree < best_degree ||
          (degree == best_degree && best_touched && !touched[c])) {
        best = c;
        best_degree = degree;
        best_touched = touched[c];
      }
    }
    const int p = best;
    Pivot pv{p, static_cast<int>(nbs_.size()), 0, static_cast<int>(ups_.size()), 0};
    for (int j = 0; j < n_; ++j)
      if (!done[j] && linked[std::size_t(p) * n_ + j]) nbs_.push_back({j, id(p, j), p > j});
    pv.nb_end = static_cast<int>(nbs_.size());
    for (int a = pv.nb_begin; a < pv.nb_end; ++a)
      for (int b = a; b < pv.nb_end; ++b) {
        const int j = nbs_[a].cell, k = nbs_[b].cell;
        if (a == b) {
          ups_.push_back({a, b, -1, false});
          continue;
        }
        int& q = id(j, k);
        if (q < 0) q = num_pairs_++;  // fill-in
        linked[std::size_t(j) * n_ + k] = linked[std::size_t(k) * n_ + j] = 1;
        ups_.push_back({a, b, q, j > k});
      }
    pv.up_end = static_cast<int>(ups_.size());
    pivots_.push_back(pv);
    done[p] = 1;
    std::fill(touched.begin(), touched.end(), 0);
    for (int a = pv.nb_begin; a < pv.nb_end; ++a) touched[nbs_[a].cell] = 1;
  }
  w_ = 0;
}

void DragSolve::set_lanes(int lanes) {
  w_ = lanes;
  const std::size_t nw = std::size_t(n_) * lanes, pw = std::size_t(num_pairs_) * lanes;
  for (std::vector<double>* v : {&dxx_, &dxy_, &dyy_, &ixx_, &ixy_, &iyy_, &rx_, &ry_})
    v->resize(nw);
  for (int t = 0; t < 4; ++t) {
    u_[t].resize(pw);
    m_[t].resize(pw);
  }
}

namespace {

using In2 = Vec2Lanes<const double>;
using Out2 = Vec2Lanes<double>;
using InSym = Sym2Lanes<const double>;
using InMat = Mat2Lanes<const double>;

// The operations on 2x2 blocks of one item, over the lanes. Each reads its inputs into locals
// before it writes: a view may, for all the compiler knows, alias another, and at W = 1 (no lane
// loop to vectorise) a store would otherwise force the loads after it again.
// d = I + hm g, r = hm f.
template <int W>
inline void own_block(int w, double hm, InSym g, In2 f, Sym2Lanes<double> d, Out2 r) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double gxx = g.xx[l], gxy = g.xy[l], gyy = g.yy[l], fx = f.x[l], fy = f.y[l];
    d.xx[l] = 1.0 + hm * gxx;
    d.xy[l] = hm * gxy;
    d.yy[l] = 1.0 + hm * gyy;
    r.x[l] = hm * fx;
    r.y[l] = hm * fy;
  }
}

// i = d^-1 (d symmetric), and y = i r written over r.
template <int W>
inline void invert(int w, InSym d, Sym2Lanes<double> i, Out2 r) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double dxx = d.xx[l], dxy = d.xy[l], dyy = d.yy[l], x = r.x[l], y = r.y[l];
    const double s = 1.0 / (dxx * dyy - dxy * dxy);
    const double a = s * dyy, b = -s * dxy, c = s * dxx;
    i.xx[l] = a;
    i.xy[l] = b;
    i.yy[l] = c;
    r.x[l] = a * x + b * y;
    r.y[l] = b * x + c * y;
  }
}

// m = W = d^-1 U for the pivot's inverse i = d^-1 and U = A[p][j], and r_j -= U^T y_p.
template <int W>
inline void multiplier(int w, InSym i, InMat u, Mat2Lanes<double> m, In2 yp, Out2 rj) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double ia = i.xx[l], ib = i.xy[l], ic = i.yy[l];
    const double a00 = u.a00[l], a01 = u.a01[l], a10 = u.a10[l], a11 = u.a11[l];
    const double yx = yp.x[l], yy = yp.y[l], rx = rj.x[l], ry = rj.y[l];
    m.a00[l] = ia * a00 + ib * a10;
    m.a01[l] = ia * a01 + ib * a11;
    m.a10[l] = ib * a00 + ic * a10;
    m.a11[l] = ib * a01 + ic * a11;
    rj.x[l] = rx - (a00 * yx + a10 * yy);
    rj.y[l] = ry - (a01 * yx + a11 * yy);
  }
}

// A[j][j] -= U_pj^T W_pj, the symmetric own block d.
template <int W>
inline void schur_own(int w, InMat u, InMat m, Sym2Lanes<double> d) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double a00 = u.a00[l], a01 = u.a01[l], a10 = u.a10[l], a11 = u.a11[l];
    const double m0 = m.a00[l], m1 = m.a01[l], m2 = m.a10[l], m3 = m.a11[l];
    const double dxx = d.xx[l], dxy = d.xy[l], dyy = d.yy[l];
    d.xx[l] = dxx - (a00 * m0 + a10 * m2);
    d.xy[l] = dxy - (a00 * m1 + a10 * m3);
    d.yy[l] = dyy - (a01 * m1 + a11 * m3);
  }
}

// A[j][k] -= U_pj^T W_pk (t: the target block, transposed where stored so).
template <int W>
inline void schur_pair(int w, InMat u, InMat m, Mat2Lanes<double> t) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double a00 = u.a00[l], a01 = u.a01[l], a10 = u.a10[l], a11 = u.a11[l];
    const double m0 = m.a00[l], m1 = m.a01[l], m2 = m.a10[l], m3 = m.a11[l];
    const double t0 = t.a00[l], t1 = t.a01[l], t2 = t.a10[l], t3 = t.a11[l];
    t.a00[l] = t0 - (a00 * m0 + a10 * m2);
    t.a01[l] = t1 - (a00 * m1 + a10 * m3);
    t.a10[l] = t2 - (a01 * m0 + a11 * m2);
    t.a11[l] = t3 - (a01 * m1 + a11 * m3);
  }
}

// x_p -= W_pj x_j.
template <int W>
inline void back_substitute(int w, InMat m, In2 xj, Out2 xp) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double m0 = m.a00[l], m1 = m.a01[l], m2 = m.a10[l], m3 = m.a11[l];
    const double x = xj.x[l], y = xj.y[l], px = xp.x[l], py = xp.y[l];
    xp.x[l] = px - (m0 * x + m1 * y);
    xp.y[l] = py - (m2 * x + m3 * y);
  }
}

}  // namespace

template <int W>
void DragSolve::solve_lanes(double hm, bool coupled, const WorldForces& f, double* dvx,
                            double* dvy) {
  const int w = W > 0 ? W : w_;
  const InSym g{f.gxx.data(), f.gxy.data(), f.gyy.data()};
  const In2 force{f.fx.data(), f.fy.data()};
  const Sym2Lanes<double> own{dxx_.data(), dxy_.data(), dyy_.data()};
  const Sym2Lanes<double> inv{ixx_.data(), ixy_.data(), iyy_.data()};
  const Out2 r{rx_.data(), ry_.data()};
  for (int c = 0; c < n_; ++c) {
    const std::size_t o = std::size_t(c) * w;
    own_block<W>(w, hm, g.at(o), force.at(o), own.at(o), r.at(o));
  }
  if (!coupled) {
    for (int c = 0; c < n_; ++c) {
      const std::size_t o = std::size_t(c) * w;
      invert<W>(w, own.at(o), inv.at(o), r.at(o));
    }
    std::copy_n(r.x, std::size_t(n_) * w, dvx);
    std::copy_n(r.y, std::size_t(n_) * w, dvy);
    return;
  }
  for (std::vector<double>& u : u_) std::fill(u.begin(), u.end(), 0.0);
  const Mat2Lanes<double> u{u_[0].data(), u_[1].data(), u_[2].data(), u_[3].data()};
  for (std::size_t q = 0; q < edge_pair_.size(); ++q) {
    if (edge_pair_[q] < 0) continue;
    const std::size_t o = std::size_t(edge_pair_[q]) * w, e = q * w;
#pragma omp simd
    for (int l = 0; l < w; ++l) {
      const double xy = hm * f.oxy[e + l];
      u.a00[o + l] += hm * f.oxx[e + l];
      u.a01[o + l] += xy;
      u.a10[o + l] += xy;
      u.a11[o + l] += hm * f.oyy[e + l];
    }
  }
  const Mat2Lanes<double> m{m_[0].data(), m_[1].data(), m_[2].data(), m_[3].data()};
  // A[p][j] is the stored block, or its transpose.
  const auto block = [&](std::size_t o, bool flip) {
    return flip ? u.at(o).transposed() : u.at(o);
  };
  for (const Pivot& pv : pivots_) {
    const std::size_t op = std::size_t(pv.cell) * w;
    invert<W>(w, own.at(op), inv.at(op), r.at(op));
    for (int a = pv.nb_begin; a < pv.nb_end; ++a) {
      const Neighbour& nb = nbs_[a];
      const std::size_t o = std::size_t(nb.pair) * w, oj = std::size_t(nb.cell) * w;
      multiplier<W>(w, inv.at(op), block(o, nb.flip), m.at(o), r.at(op), r.at(oj));
    }
    for (int q = pv.up_begin; q < pv.up_end; ++q) {
      const Update& up = ups_[q];
      const Neighbour& j = nbs_[up.j];
      const std::size_t oj = std::size_t(j.pair) * w, ok = std::size_t(nbs_[up.k].pair) * w;
      if (up.pair < 0) {
        schur_own<W>(w, block(oj, j.flip), m.at(ok), own.at(std::size_t(j.cell) * w));
        continue;
      }
      schur_pair<W>(w, block(oj, j.flip), m.at(ok), block(std::size_t(up.pair) * w, up.flip));
    }
  }
  // Back substitution: x_p = y_p - sum_j W_pj x_j, latest pivot first.
  for (auto it = pivots_.rbegin(); it != pivots_.rend(); ++it) {
    const std::size_t op = std::size_t(it->cell) * w;
    for (int a = it->nb_begin; a < it->nb_end; ++a) {
      const std::size_t o = std::size_t(nbs_[a].pair) * w, oj = std::size_t(nbs_[a].cell) * w;
      back_substitute<W>(w, m.at(o), r.at(oj), r.at(op));
    }
  }
  std::copy_n(r.x, std::size_t(n_) * w, dvx);
  std::copy_n(r.y, std::size_t(n_) * w, dvy);
}

void DragSolve::solve(double hm, bool coupled, const WorldForces& f, std::vector<double>& dvx,
                      std::vector<double>& dvy, LaneTarget target) {
  run_lanes(target, [&] {
    with_lane_count(w_, [&]<int W>() { solve_lanes<W>(hm, coupled, f, dvx.data(), dvy.data()); });
  });
}

}  // namespace animat
