#include "physics_native/native_cycle_solve.h"

#include <emmintrin.h>

#include <utility>

namespace animat {

bool OutlineCycle::prepare(const ForceWorkspace& ws, std::span<const int> edges, int num_cells) {
  cells_.clear();
  edges_.clear();
  const int no = static_cast<int>(edges.size());
  if (no < 3) return false;
  // Each cell must have exactly two of the edges; first/second hold positions in `edges`.
  std::vector<int> first(num_cells, -1), second(num_cells, -1);
  for (int j = 0; j < no; ++j) {
    const int e = ws.outline[edges[j]];
    for (int c : {ws.a[e], ws.b[e]}) {
      if (first[c] < 0) {
        first[c] = j;
      } else if (second[c] < 0) {
        second[c] = j;
      } else {
        return false;
      }
    }
  }
  // Walk it from the first edge; it must come back having used every edge once.
  const int start = ws.a[ws.outline[edges[0]]];
  int cell = start, j = 0;
  for (int i = 0; i < no; ++i) {
    if (second[cell] < 0) break;  // an end of a path, not a cycle
    cells_.push_back(cell);
    edges_.push_back(edges[j]);
    const int e = ws.outline[edges[j]];
    cell = ws.a[e] == cell ? ws.b[e] : ws.a[e];
    j = first[cell] == j ? second[cell] : first[cell];
    if (cell == start && i + 1 < no) break;
  }
  if (cell != start || static_cast<int>(cells_.size()) != no) {
    cells_.clear();
    edges_.clear();
    return false;
  }
  c_.resize(no);
  r_.resize(no);
  return true;
}

namespace {

// A general 2x2 block [a b; c d], a symmetric one [xx xy; xy yy], and a 2x3 right-hand side
// (column 0 the right-hand side, columns 1-2 the coefficients of x_0), row-major. Plain
// structs: Eigen's fixed-size 2x2 code went through the stack here (store-forwarding stalls).
using General = std::array<double, 4>;
struct Sym {
  double xx, xy, yy;
};
using Rhs = std::array<double, 6>;

General inverse(const General& m) {
  const double inv_det = 1.0 / (m[0] * m[3] - m[1] * m[2]);
  return {inv_det * m[3], -inv_det * m[1], -inv_det * m[2], inv_det * m[0]};
}

// m * s with s symmetric.
General times(const General& m, const Sym& s) {
  return {m[0] * s.xx + m[1] * s.xy, m[0] * s.xy + m[1] * s.yy, m[2] * s.xx + m[3] * s.xy,
          m[2] * s.xy + m[3] * s.yy};
}

// d - s * m.
General minus_product(const Sym& d, const Sym& s, const General& m) {
  return {d.xx - (s.xx * m[0] + s.xy * m[2]), d.xy - (s.xx * m[1] + s.xy * m[3]),
          d.xy - (s.xy * m[0] + s.yy * m[2]), d.yy - (s.xy * m[1] + s.yy * m[3])};
}

General minus_product(const General& d, const Sym& s, const General& m) {
  return {d[0] - (s.xx * m[0] + s.xy * m[2]), d[1] - (s.xx * m[1] + s.xy * m[3]),
          d[2] - (s.xy * m[0] + s.yy * m[2]), d[3] - (s.xy * m[1] + s.yy * m[3])};
}

// r -= a * q, a general or symmetric.
void subtract(Rhs& r, double a00, double a01, double a10, double a11, const Rhs& q) {
  for (int j = 0; j < 3; ++j) {
    r[j] -= a00 * q[j] + a01 * q[3 + j];
    r[3 + j] -= a10 * q[j] + a11 * q[3 + j];
  }
}
void subtract(Rhs& r, const Sym& s, const Rhs& q) {
  subtract(r, s.xx, s.xy, s.xy, s.yy, q);
}
void subtract(Rhs& r, const General& m, const Rhs& q) {
  subtract(r, m[0], m[1], m[2], m[3], q);
}

Rhs times(const General& m, const Rhs& q) {
  Rhs out;
  for (int j = 0; j < 3; ++j) {
    out[j] = m[0] * q[j] + m[1] * q[3 + j];
    out[3 + j] = m[2] * q[j] + m[3] * q[3 + j];
  }
  return out;
}

// Two rows at once, one per vector lane (lane 0 the top chain's row, lane 1 the bottom one's):
// each entry of a block or right-hand side for both rows in one vector. SSE2 arithmetic only,
// which every x86-64 has (the compiler fuses multiply-adds where the target has FMA).
struct Rhs2 {
  __m128d e[6];  // R (2x3, row-major)
};
struct Pair {
  __m128d c[4];  // C (general 2x2, row-major)
  Rhs2 r;
};

__m128d both(double top, double bottom) {
  return _mm_set_pd(bottom, top);
}
__m128d madd(__m128d a, __m128d b, __m128d c) {  // a b + c
  return _mm_add_pd(_mm_mul_pd(a, b), c);
}

Rhs2 pack(const Rhs& top, const Rhs& bottom) {
  Rhs2 out;
  for (int e = 0; e < 6; ++e) out.e[e] = both(top[e], bottom[e]);
  return out;
}
void unpack(const Rhs2& v, Rhs& top, Rhs& bottom) {
  for (int e = 0; e < 6; ++e) {
    _mm_storel_pd(&top[e], v.e[e]);
    _mm_storeh_pd(&bottom[e], v.e[e]);
  }
}
void unpack(const Pair& v, General& c_top, General& c_bottom, Rhs& r_top, Rhs& r_bottom) {
  for (int e = 0; e < 4; ++e) {
    _mm_storel_pd(&c_top[e], v.c[e]);
    _mm_storeh_pd(&c_bottom[e], v.c[e]);
  }
  unpack(v.r, r_top, r_bottom);
}

// One row of each chain, as the scalar sweep: piv = D - A C_prev, q = r - A R_prev (A the
// coupling away from the row), then C = piv^-1 T and R = piv^-1 q (T the coupling towards k).
Pair eliminate_pair(const Pair& prev, const Sym& d_top, const Sym& d_bottom, const Sym& t_top,
                    const Sym& t_bottom, const Sym& a_top, const Sym& a_bottom, const Rhs& r_top,
                    const Rhs& r_bottom) {
  const __m128d axx = both(a_top.xx, a_bottom.xx), axy = both(a_top.xy, a_bottom.xy);
  const __m128d ayy = both(a_top.yy, a_bottom.yy);
  const __m128d* c = prev.c;
  const __m128d p0 =
      _mm_sub_pd(both(d_top.xx, d_bottom.xx), madd(axx, c[0], _mm_mul_pd(axy, c[2])));
  const __m128d p1 =
      _mm_sub_pd(both(d_top.xy, d_bottom.xy), madd(axx, c[1], _mm_mul_pd(axy, c[3])));
  const __m128d p2 =
      _mm_sub_pd(both(d_top.xy, d_bottom.xy), madd(axy, c[0], _mm_mul_pd(ayy, c[2])));
  const __m128d p3 =
      _mm_sub_pd(both(d_top.yy, d_bottom.yy), madd(axy, c[1], _mm_mul_pd(ayy, c[3])));
  const Rhs2 r = pack(r_top, r_bottom);
  __m128d q[6];
  for (int col = 0; col < 3; ++col) {
    const __m128d u = prev.r.e[col], w = prev.r.e[3 + col];
    q[col] = _mm_sub_pd(r.e[col], madd(axx, u, _mm_mul_pd(axy, w)));
    q[3 + col] = _mm_sub_pd(r.e[3 + col], madd(axy, u, _mm_mul_pd(ayy, w)));
  }
  const __m128d inv_det =
      _mm_div_pd(_mm_set1_pd(1.0), _mm_sub_pd(_mm_mul_pd(p0, p3), _mm_mul_pd(p1, p2)));
  const __m128d i0 = _mm_mul_pd(inv_det, p3), i3 = _mm_mul_pd(inv_det, p0);
  const __m128d i1 = _mm_sub_pd(_mm_setzero_pd(), _mm_mul_pd(inv_det, p1));
  const __m128d i2 = _mm_sub_pd(_mm_setzero_pd(), _mm_mul_pd(inv_det, p2));
  const __m128d txx = both(t_top.xx, t_bottom.xx), txy = both(t_top.xy, t_bottom.xy);
  const __m128d tyy = both(t_top.yy, t_bottom.yy);
  Pair next;
  next.c[0] = madd(i0, txx, _mm_mul_pd(i1, txy));
  next.c[1] = madd(i0, txy, _mm_mul_pd(i1, tyy));
  next.c[2] = madd(i2, txx, _mm_mul_pd(i3, txy));
  next.c[3] = madd(i2, txy, _mm_mul_pd(i3, tyy));
  for (int col = 0; col < 3; ++col) {
    next.r.e[col] = madd(i0, q[col], _mm_mul_pd(i1, q[3 + col]));
    next.r.e[3 + col] = madd(i2, q[col], _mm_mul_pd(i3, q[3 + col]));
  }
  return next;
}

// The way back for one row of each chain: r -= C r_prev.
Rhs2 substitute_pair(const Rhs2& prev, const General& c_top, const General& c_bottom,
                     const Rhs& r_top, const Rhs& r_bottom) {
  const __m128d c0 = both(c_top[0], c_bottom[0]), c1 = both(c_top[1], c_bottom[1]);
  const __m128d c2 = both(c_top[2], c_bottom[2]), c3 = both(c_top[3], c_bottom[3]);
  Rhs2 out = pack(r_top, r_bottom);
  for (int col = 0; col < 3; ++col) {
    const __m128d u = prev.e[col], w = prev.e[3 + col];
    out.e[col] = _mm_sub_pd(out.e[col], madd(c0, u, _mm_mul_pd(c1, w)));
    out.e[3 + col] = _mm_sub_pd(out.e[3 + col], madd(c2, u, _mm_mul_pd(c3, w)));
  }
  return out;
}

}  // namespace

void OutlineCycle::solve(const Eigen::ArrayXd& dxx, const Eigen::ArrayXd& dxy,
                         const Eigen::ArrayXd& dyy, const Eigen::ArrayXd& gxx,
                         const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy,
                         const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry, Eigen::ArrayXd& x,
                         Eigen::ArrayXd& y) {
  const int m = static_cast<int>(cells_.size());
  auto diag = [&](int i) {
    const int c = cells_[i];
    return Sym{dxx[c], dxy[c], dyy[c]};
  };
  auto coupling = [&](int i) {  // between c_i and c_{i+1}
    const int k = edges_[i];
    return Sym{gxx[k], gxy[k], gyy[k]};
  };
  // Chain 1 .. m-1 with x_0 moved to the right: rows 1 and m-1 carry -B x_0. Row i reads
  // G_{i-1} y_{i-1} + D_i y_i + G_i y_{i+1} = R_i.
  const Sym b0 = coupling(0), bl = coupling(m - 1);
  for (int i = 1; i < m; ++i) r_[i] = {rx[cells_[i]], 0.0, 0.0, ry[cells_[i]], 0.0, 0.0};
  for (const auto& [i, b] : {std::pair{1, b0}, std::pair{m - 1, bl}}) {
    r_[i][1] += b.xx;
    r_[i][2] += b.xy;
    r_[i][4] += b.xy;
    r_[i][5] += b.yy;
  }
  // Twisted block Thomas: eliminate from both ends at once towards row k (two independent
  // chains, half as long as one): above k, y_i = T_i - C_i y_{i+1}; below, y_i = S_i - E_i y_{i-1}.
  // c_ holds C (i < k) and E (i > k), r_ holds T and S. The chains run side by side in the two
  // lanes of a vector (lane 0 from the top, lane 1 from the bottom), each carrying its previous
  // row in registers; an odd cycle's bottom chain has one row more, done alone.
  const int k = m / 2;
  const int top = k - 1, bottom = m - 1 - k;  // rows each chain eliminates; bottom - top is 0 or 1
  {
    Pair prev{};  // zero before the first rows: nothing to subtract
    for (int t = 0; t < top; ++t) {
      const int i = 1 + t, j = m - 1 - t;
      prev = eliminate_pair(prev, diag(i), diag(j), coupling(i), coupling(j - 1), coupling(i - 1),
                            coupling(j), r_[i], r_[j]);
      unpack(prev, c_[i], c_[j], r_[i], r_[j]);
    }
  }
  if (bottom > top) {
    const int j = m - 1 - top;
    const Sym d = diag(j), away = coupling(j);
    General piv{d.xx, d.xy, d.xy, d.yy};
    if (j < m - 1) {
      piv = minus_product(d, away, c_[j + 1]);
      subtract(r_[j], away, r_[j + 1]);
    }
    const General inv = inverse(piv);
    c_[j] = times(inv, coupling(j - 1));
    r_[j] = times(inv, r_[j]);
  }
  // Row k from both sides, then outwards.
  const Sym dk = diag(k);
  General piv{dk.xx, dk.xy, dk.xy, dk.yy};
  if (k > 1) {
    piv = minus_product(piv, coupling(k - 1), c_[k - 1]);
    subtract(r_[k], coupling(k - 1), r_[k - 1]);
  }
  if (k < m - 1) {
    piv = minus_product(piv, coupling(k), c_[k + 1]);
    subtract(r_[k], coupling(k), r_[k + 1]);
  }
  r_[k] = times(inverse(piv), r_[k]);
  if (bottom > top) subtract(r_[k + 1], c_[k + 1], r_[k]);
  {
    const int first_bottom = bottom > top ? k + 2 : k + 1;
    Rhs2 prev = pack(r_[k], r_[first_bottom - 1]);
    for (int t = 0; t < top; ++t) {
      const int i = k - 1 - t, j = first_bottom + t;
      prev = substitute_pair(prev, c_[i], c_[j], r_[i], r_[j]);
      unpack(prev, r_[i], r_[j]);
    }
  }
  // Row 0: (D_0 - B_0 Z_1 - B_{m-1} Z_{m-1}) x_0 = r_0 - B_0 y_1 - B_{m-1} y_{m-1}, with
  // y_i = Y_i - Z_i x_0 held in r_[i] (Y column 0, Z columns 1-2).
  auto z = [&](int i) { return General{r_[i][1], r_[i][2], r_[i][4], r_[i][5]}; };
  const General s0 = minus_product(minus_product(diag(0), b0, z(1)), bl, z(m - 1));
  const double ax = rx[cells_[0]] - (b0.xx * r_[1][0] + b0.xy * r_[1][3]) -
                    (bl.xx * r_[m - 1][0] + bl.xy * r_[m - 1][3]);
  const double ay = ry[cells_[0]] - (b0.xy * r_[1][0] + b0.yy * r_[1][3]) -
                    (bl.xy * r_[m - 1][0] + bl.yy * r_[m - 1][3]);
  const General si = inverse(s0);
  const double x0 = si[0] * ax + si[1] * ay, y0 = si[2] * ax + si[3] * ay;
  x[cells_[0]] = x0;
  y[cells_[0]] = y0;
  for (int i = 1; i < m; ++i) {
    x[cells_[i]] = r_[i][0] - (r_[i][1] * x0 + r_[i][2] * y0);
    y[cells_[i]] = r_[i][3] - (r_[i][4] * x0 + r_[i][5] * y0);
  }
}

}  // namespace animat
