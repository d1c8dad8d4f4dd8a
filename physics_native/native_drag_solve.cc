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

// The operations on 2x2 blocks of one item, over the lanes (restrict parameters: GCC
// vectorises the lane loop).
template <int W>
inline void own_block(int w, double hm, const double* __restrict gxx, const double* __restrict gxy,
                      const double* __restrict gyy, const double* __restrict fx,
                      const double* __restrict fy, double* __restrict dxx, double* __restrict dxy,
                      double* __restrict dyy, double* __restrict rx, double* __restrict ry) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    dxx[l] = 1.0 + hm * gxx[l];
    dxy[l] = hm * gxy[l];
    dyy[l] = 1.0 + hm * gyy[l];
    rx[l] = hm * fx[l];
    ry[l] = hm * fy[l];
  }
}

// i = d^-1 (d symmetric), and y = i r written over r.
template <int W>
inline void invert(int w, const double* __restrict dxx, const double* __restrict dxy,
                   const double* __restrict dyy, double* __restrict ixx, double* __restrict ixy,
                   double* __restrict iyy, double* __restrict rx, double* __restrict ry) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    const double s = 1.0 / (dxx[l] * dyy[l] - dxy[l] * dxy[l]);
    const double a = s * dyy[l], b = -s * dxy[l], c = s * dxx[l];
    ixx[l] = a;
    ixy[l] = b;
    iyy[l] = c;
    const double x = rx[l], y = ry[l];
    rx[l] = a * x + b * y;
    ry[l] = b * x + c * y;
  }
}

// W = d^-1 U for the pivot's inverse d^-1 (ia, ib, ic) and U = A[p][j] (a00 .. a11), and
// r_j -= U^T y_p.
template <int W>
inline void multiplier(int w, const double* __restrict ia, const double* __restrict ib,
                       const double* __restrict ic, const double* __restrict a00,
                       const double* __restrict a01, const double* __restrict a10,
                       const double* __restrict a11, double* __restrict m0, double* __restrict m1,
                       double* __restrict m2, double* __restrict m3, const double* __restrict yx,
                       const double* __restrict yy, double* __restrict rx, double* __restrict ry) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    m0[l] = ia[l] * a00[l] + ib[l] * a10[l];
    m1[l] = ia[l] * a01[l] + ib[l] * a11[l];
    m2[l] = ib[l] * a00[l] + ic[l] * a10[l];
    m3[l] = ib[l] * a01[l] + ic[l] * a11[l];
    rx[l] -= a00[l] * yx[l] + a10[l] * yy[l];
    ry[l] -= a01[l] * yx[l] + a11[l] * yy[l];
  }
}

// A[j][j] -= U_pj^T W_pj, the symmetric own block (xx, xy, yy).
template <int W>
inline void schur_own(int w, const double* __restrict a00, const double* __restrict a01,
                      const double* __restrict a10, const double* __restrict a11,
                      const double* __restrict m0, const double* __restrict m1,
                      const double* __restrict m2, const double* __restrict m3,
                      double* __restrict dxx, double* __restrict dxy, double* __restrict dyy) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    dxx[l] -= a00[l] * m0[l] + a10[l] * m2[l];
    dxy[l] -= a00[l] * m1[l] + a10[l] * m3[l];
    dyy[l] -= a01[l] * m1[l] + a11[l] * m3[l];
  }
}

// A[j][k] -= U_pj^T W_pk (t0 .. t3: the target block's entries, transposed where stored so).
template <int W>
inline void schur_pair(int w, const double* __restrict a00, const double* __restrict a01,
                       const double* __restrict a10, const double* __restrict a11,
                       const double* __restrict m0, const double* __restrict m1,
                       const double* __restrict m2, const double* __restrict m3,
                       double* __restrict t0, double* __restrict t1, double* __restrict t2,
                       double* __restrict t3) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    t0[l] -= a00[l] * m0[l] + a10[l] * m2[l];
    t1[l] -= a00[l] * m1[l] + a10[l] * m3[l];
    t2[l] -= a01[l] * m0[l] + a11[l] * m2[l];
    t3[l] -= a01[l] * m1[l] + a11[l] * m3[l];
  }
}

// x_p -= W_pj x_j.
template <int W>
inline void back_substitute(int w, const double* __restrict m0, const double* __restrict m1,
                            const double* __restrict m2, const double* __restrict m3,
                            const double* __restrict xj, const double* __restrict yj,
                            double* __restrict xp, double* __restrict yp) {
  if constexpr (W > 0) w = W;
#pragma omp simd
  for (int l = 0; l < w; ++l) {
    xp[l] -= m0[l] * xj[l] + m1[l] * yj[l];
    yp[l] -= m2[l] * xj[l] + m3[l] * yj[l];
  }
}

}  // namespace

template <int W>
void DragSolve::solve_lanes(double hm, bool coupled, const WorldForces& f, double* dvx,
                            double* dvy) {
  const int w = W > 0 ? W : w_;
  for (int c = 0; c < n_; ++c) {
    const std::size_t o = std::size_t(c) * w;
    own_block<W>(w, hm, f.gxx.data() + o, f.gxy.data() + o, f.gyy.data() + o, f.fx.data() + o,
                 f.fy.data() + o, dxx_.data() + o, dxy_.data() + o, dyy_.data() + o, rx_.data() + o,
                 ry_.data() + o);
  }
  if (!coupled) {
    for (int c = 0; c < n_; ++c) {
      const std::size_t o = std::size_t(c) * w;
      invert<W>(w, dxx_.data() + o, dxy_.data() + o, dyy_.data() + o, ixx_.data() + o,
                ixy_.data() + o, iyy_.data() + o, rx_.data() + o, ry_.data() + o);
    }
    std::copy_n(rx_.data(), std::size_t(n_) * w, dvx);
    std::copy_n(ry_.data(), std::size_t(n_) * w, dvy);
    return;
  }
  for (std::vector<double>& u : u_) std::fill(u.begin(), u.end(), 0.0);
  double* u0 = u_[0].data();
  double* u1 = u_[1].data();
  double* u2 = u_[2].data();
  double* u3 = u_[3].data();
  for (std::size_t q = 0; q < edge_pair_.size(); ++q) {
    if (edge_pair_[q] < 0) continue;
    const std::size_t o = std::size_t(edge_pair_[q]) * w, e = q * w;
#pragma omp simd
    for (int l = 0; l < w; ++l) {
      const double xy = hm * f.oxy[e + l];
      u0[o + l] += hm * f.oxx[e + l];
      u1[o + l] += xy;
      u2[o + l] += xy;
      u3[o + l] += hm * f.oyy[e + l];
    }
  }
  double* m0 = m_[0].data();
  double* m1 = m_[1].data();
  double* m2 = m_[2].data();
  double* m3 = m_[3].data();
  double* rx = rx_.data();
  double* ry = ry_.data();
  for (const Pivot& pv : pivots_) {
    const std::size_t op = std::size_t(pv.cell) * w;
    invert<W>(w, dxx_.data() + op, dxy_.data() + op, dyy_.data() + op, ixx_.data() + op,
              ixy_.data() + op, iyy_.data() + op, rx + op, ry + op);
    // U = A[p][j]: the stored block, or its transpose (entries 1 and 2 swapped).
    for (int a = pv.nb_begin; a < pv.nb_end; ++a) {
      const Neighbour& nb = nbs_[a];
      const std::size_t o = std::size_t(nb.pair) * w, oj = std::size_t(nb.cell) * w;
      multiplier<W>(w, ixx_.data() + op, ixy_.data() + op, iyy_.data() + op, u0 + o,
                    (nb.flip ? u2 : u1) + o, (nb.flip ? u1 : u2) + o, u3 + o, m0 + o, m1 + o,
                    m2 + o, m3 + o, rx + op, ry + op, rx + oj, ry + oj);
    }
    for (int q = pv.up_begin; q < pv.up_end; ++q) {
      const Update& up = ups_[q];
      const Neighbour& j = nbs_[up.j];
      const std::size_t oj = std::size_t(j.pair) * w, ok = std::size_t(nbs_[up.k].pair) * w;
      const double* a01 = (j.flip ? u2 : u1) + oj;
      const double* a10 = (j.flip ? u1 : u2) + oj;
      if (up.pair < 0) {
        const std::size_t oc = std::size_t(j.cell) * w;
        schur_own<W>(w, u0 + oj, a01, a10, u3 + oj, m0 + ok, m1 + ok, m2 + ok, m3 + ok,
                     dxx_.data() + oc, dxy_.data() + oc, dyy_.data() + oc);
        continue;
      }
      const std::size_t o = std::size_t(up.pair) * w;
      schur_pair<W>(w, u0 + oj, a01, a10, u3 + oj, m0 + ok, m1 + ok, m2 + ok, m3 + ok, u0 + o,
                    (up.flip ? u2 : u1) + o, (up.flip ? u1 : u2) + o, u3 + o);
    }
  }
  // Back substitution: x_p = y_p - sum_j W_pj x_j, latest pivot first.
  for (auto it = pivots_.rbegin(); it != pivots_.rend(); ++it) {
    const std::size_t op = std::size_t(it->cell) * w;
    for (int a = it->nb_begin; a < it->nb_end; ++a) {
      const std::size_t o = std::size_t(nbs_[a].pair) * w, oj = std::size_t(nbs_[a].cell) * w;
      back_substitute<W>(w, m0 + o, m1 + o, m2 + o, m3 + o, rx + oj, ry + oj, rx + op, ry + op);
    }
  }
  std::copy_n(rx, std::size_t(n_) * w, dvx);
  std::copy_n(ry, std::size_t(n_) * w, dvy);
}

void DragSolve::solve(double hm, bool coupled, const WorldForces& f, std::vector<double>& dvx,
                      std::vector<double>& dvy, LaneTarget target) {
  run_lanes(target, [&] {
    with_lane_count(w_, [&]<int W>() { solve_lanes<W>(hm, coupled, f, dvx.data(), dvy.data()); });
  });
}

}  // namespace animat
