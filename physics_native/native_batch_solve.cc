#include "physics_native/native_batch_solve.h"

#include <algorithm>

namespace animat {

void BatchDragSolve::prepare(int num_cells, std::span<const int> ends_a,
                             std::span<const int> ends_b) {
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
  std::vector<char> done(n_, 0);
  for (int step = 0; step < n_; ++step) {
    int best = -1, best_degree = 0;
    for (int c = 0; c < n_; ++c) {
      if (done[c]) continue;
      int degree = 0;
      for (int j = 0; j < n_; ++j) degree += !done[j] && linked[std::size_t(c) * n_ + j];
      if (best < 0 || degree < best_degree) {
        best = c;
        best_degree = degree;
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
  }
  w_ = 0;
}

void BatchDragSolve::set_lanes(int lanes) {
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

}  // namespace

template <int W>
void BatchDragSolve::solve_lanes(double hm, bool coupled, const BatchForceOut& f, double* dvx,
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
  double* u0 = u_[0].data();
  double* u1 = u_[1].data();
  double* u2 = u_[2].data();
  double* u3 = u_[3].data();
  std::fill(u_[0].begin(), u_[0].end(), 0.0);
  std::fill(u_[1].begin(), u_[1].end(), 0.0);
  std::fill(u_[2].begin(), u_[2].end(), 0.0);
  std::fill(u_[3].begin(), u_[3].end(), 0.0);
  for (std::size_t q = 0; q < edge_pair_.size(); ++q) {
    if (edge_pair_[q] < 0) continue;
    const std::size_t o = std::size_t(edge_pair_[q]) * w, e = q * w;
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
    const double* ia = ixx_.data() + op;
    const double* ib = ixy_.data() + op;
    const double* ic = iyy_.data() + op;
    // U = A[p][j]: the stored block, or its transpose (entries 1 and 2 swapped).
    for (int a = pv.nb_begin; a < pv.nb_end; ++a) {
      const Neighbour& nb = nbs_[a];
      const std::size_t o = std::size_t(nb.pair) * w, oj = std::size_t(nb.cell) * w;
      const double* v1 = nb.flip ? u2 : u1;
      const double* v2 = nb.flip ? u1 : u2;
      for (int l = 0; l < w; ++l) {
        const double a00 = u0[o + l], a01 = v1[o + l], a10 = v2[o + l], a11 = u3[o + l];
        m0[o + l] = ia[l] * a00 + ib[l] * a10;
        m1[o + l] = ia[l] * a01 + ib[l] * a11;
        m2[o + l] = ib[l] * a00 + ic[l] * a10;
        m3[o + l] = ib[l] * a01 + ic[l] * a11;
        const double yx = rx[op + l], yy = ry[op + l];
        rx[oj + l] -= a00 * yx + a10 * yy;
        ry[oj + l] -= a01 * yx + a11 * yy;
      }
    }
    for (int q = pv.up_begin; q < pv.up_end; ++q) {
      const Update& up = ups_[q];
      const Neighbour& j = nbs_[up.j];
      const Neighbour& k = nbs_[up.k];
      const std::size_t oj = std::size_t(j.pair) * w, ok = std::size_t(k.pair) * w;
      const double* v1 = j.flip ? u2 : u1;
      const double* v2 = j.flip ? u1 : u2;
      if (up.pair < 0) {
        const std::size_t oc = std::size_t(j.cell) * w;
        for (int l = 0; l < w; ++l) {
          const double a00 = u0[oj + l], a01 = v1[oj + l], a10 = v2[oj + l], a11 = u3[oj + l];
          dxx_[oc + l] -= a00 * m0[ok + l] + a10 * m2[ok + l];
          dxy_[oc + l] -= a00 * m1[ok + l] + a10 * m3[ok + l];
          dyy_[oc + l] -= a01 * m1[ok + l] + a11 * m3[ok + l];
        }
        continue;
      }
      const std::size_t o = std::size_t(up.pair) * w;
      double* t1 = up.flip ? u2 : u1;
      double* t2 = up.flip ? u1 : u2;
      for (int l = 0; l < w; ++l) {
        const double a00 = u0[oj + l], a01 = v1[oj + l], a10 = v2[oj + l], a11 = u3[oj + l];
        u0[o + l] -= a00 * m0[ok + l] + a10 * m2[ok + l];
        t1[o + l] -= a00 * m1[ok + l] + a10 * m3[ok + l];
        t2[o + l] -= a01 * m0[ok + l] + a11 * m2[ok + l];
        u3[o + l] -= a01 * m1[ok + l] + a11 * m3[ok + l];
      }
    }
  }
  // Back substitution: x_p = y_p - sum_j W_pj x_j, latest pivot first.
  for (auto it = pivots_.rbegin(); it != pivots_.rend(); ++it) {
    const std::size_t op = std::size_t(it->cell) * w;
    for (int a = it->nb_begin; a < it->nb_end; ++a) {
      const std::size_t o = std::size_t(nbs_[a].pair) * w, oj = std::size_t(nbs_[a].cell) * w;
      for (int l = 0; l < w; ++l) {
        const double xj = rx[oj + l], yj = ry[oj + l];
        rx[op + l] -= m0[o + l] * xj + m1[o + l] * yj;
        ry[op + l] -= m2[o + l] * xj + m3[o + l] * yj;
      }
    }
  }
  std::copy_n(rx, std::size_t(n_) * w, dvx);
  std::copy_n(ry, std::size_t(n_) * w, dvy);
}

void BatchDragSolve::solve(double hm, bool coupled, const BatchForceOut& f,
                           std::vector<double>& dvx, std::vector<double>& dvy) {
  switch (w_) {
    case 1:
      return solve_lanes<1>(hm, coupled, f, dvx.data(), dvy.data());
    case 4:
      return solve_lanes<4>(hm, coupled, f, dvx.data(), dvy.data());
    case 8:
      return solve_lanes<8>(hm, coupled, f, dvx.data(), dvy.data());
    default:
      return solve_lanes<0>(hm, coupled, f, dvx.data(), dvy.data());
  }
}

}  // namespace animat
