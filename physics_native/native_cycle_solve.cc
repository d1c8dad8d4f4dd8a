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
  pairs_.resize(no / 2);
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
// A row of each chain as the sweep carries it: C = s adj(piv) T and R = s adj(piv) q are kept
// as their adjugate products (c, r) and s = 1 / det(piv), so the next row needs s only at its
// last multiply-adds and the chain from row to row is a multiply-add, a determinant and a
// division (the products with the adjugate run while the division does).
struct Pair {
  __m128d c[4];  // adj(piv) T (general 2x2, row-major)
  Rhs2 r;        // adj(piv) q
  __m128d s;     // 1 / det(piv)
};

__m128d both(double top, double bottom) {
  return _mm_set_pd(bottom, top);
}
__m128d madd(__m128d a, __m128d b, __m128d c) {  // a b + c
  return _mm_add_pd(_mm_mul_pd(a, b), c);
}
__m128d msub(__m128d a, __m128d b, __m128d c) {  // a b - c
  return _mm_sub_pd(_mm_mul_pd(a, b), c);
}
__m128d nmadd(__m128d a, __m128d b, __m128d c) {  // c - a b
  return _mm_sub_pd(c, _mm_mul_pd(a, b));
}

Rhs2 pack(const Rhs& top, const Rhs& bottom) {
  Rhs2 out;
  for (int e = 0; e < 6; ++e) out.e[e] = both(top[e], bottom[e]);
  return out;
}
double lane(__m128d v, int l) {
  return _mm_cvtsd_f64(l ? _mm_unpackhi_pd(v, v) : v);
}
Rhs lane(const __m128d (&v)[6], int l) {
  Rhs out;
  for (int e = 0; e < 6; ++e) out[e] = lane(v[e], l);
  return out;
}
General lane(const __m128d (&v)[4], int l) {
  return {lane(v[0], l), lane(v[1], l), lane(v[2], l), lane(v[3], l)};
}

// One row of each chain, as the scalar sweep: piv = D - A C_prev, q = r - A R_prev (A the
// coupling away from the row), then C = piv^-1 T and R = piv^-1 q (T the coupling towards k).
Pair eliminate_pair(const Pair& prev, const Sym& d_top, const Sym& d_bottom, const Sym& t_top,
                    const Sym& t_bottom, const Sym& a_top, const Sym& a_bottom, const Rhs& r_top,
                    const Rhs& r_bottom) {
  const __m128d axx = both(a_top.xx, a_bottom.xx), axy = both(a_top.xy, a_bottom.xy);
  const __m128d ayy = both(a_top.yy, a_bottom.yy);
  const __m128d* c = prev.c;
  const __m128d s = prev.s;
  // A adj(piv_prev) T_prev, then piv = D - s_prev times it.
  const __m128d m0 = madd(axx, c[0], _mm_mul_pd(axy, c[2]));
  const __m128d m1 = madd(axx, c[1], _mm_mul_pd(axy, c[3]));
  const __m128d m2 = madd(axy, c[0], _mm_mul_pd(ayy, c[2]));
  const __m128d m3 = madd(axy, c[1], _mm_mul_pd(ayy, c[3]));
  const __m128d p0 = nmadd(s, m0, both(d_top.xx, d_bottom.xx));
  const __m128d p1 = nmadd(s, m1, both(d_top.xy, d_bottom.xy));
  const __m128d p2 = nmadd(s, m2, both(d_top.xy, d_bottom.xy));
  const __m128d p3 = nmadd(s, m3, both(d_top.yy, d_bottom.yy));
  const Rhs2 r = pack(r_top, r_bottom);
  __m128d q[6];
  for (int col = 0; col < 3; ++col) {
    const __m128d u = prev.r.e[col], w = prev.r.e[3 + col];
    q[col] = nmadd(s, madd(axx, u, _mm_mul_pd(axy, w)), r.e[col]);
    q[3 + col] = nmadd(s, madd(axy, u, _mm_mul_pd(ayy, w)), r.e[3 + col]);
  }
  const __m128d txx = both(t_top.xx, t_bottom.xx), txy = both(t_top.xy, t_bottom.xy);
  const __m128d tyy = both(t_top.yy, t_bottom.yy);
  Pair next;
  next.s = _mm_div_pd(_mm_set1_pd(1.0), msub(p0, p3, _mm_mul_pd(p1, p2)));
  // adj(piv) = [p3 -p1; -p2 p0].
  next.c[0] = msub(p3, txx, _mm_mul_pd(p1, txy));
  next.c[1] = msub(p3, txy, _mm_mul_pd(p1, tyy));
  next.c[2] = msub(p0, txy, _mm_mul_pd(p2, txx));
  next.c[3] = msub(p0, tyy, _mm_mul_pd(p2, txy));
  for (int col = 0; col < 3; ++col) {
    next.r.e[col] = msub(p3, q[col], _mm_mul_pd(p1, q[3 + col]));
    next.r.e[3 + col] = msub(p0, q[3 + col], _mm_mul_pd(p2, q[col]));
  }
  return next;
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
  auto rhs = [&](int i) {
    Rhs r{rx[cells_[i]], 0.0, 0.0, ry[cells_[i]], 0.0, 0.0};
    for (const auto& [row, b] : {std::pair{1, b0}, std::pair{m - 1, bl}}) {
      if (i != row) continue;
      r[1] += b.xx;
      r[2] += b.xy;
      r[4] += b.xy;
      r[5] += b.yy;
    }
    return r;
  };
  // Twisted block Thomas: eliminate from both ends at once towards row k (two independent
  // chains, half as long as one): above k, y_i = T_i - C_i y_{i+1}; below, y_i = S_i - E_i y_{i-1}.
  // The chains run side by side in the two lanes of a vector (lane 0 from the top, lane 1 from
  // the bottom): pairs_[t] holds rows 1 + t and m - 1 - t, C and E in c, T and S in r (later
  // the rows' solutions). An odd cycle's bottom chain has one row more, done alone.
  const int k = m / 2;
  const int top = k - 1, bottom = m - 1 - k;  // rows each chain eliminates; bottom - top is 0 or 1
  {
    Pair prev{};  // zero before the first rows: nothing to subtract
    for (int t = 0; t < top; ++t) {
      const int i = 1 + t, j = m - 1 - t;
      prev = eliminate_pair(prev, diag(i), diag(j), coupling(i), coupling(j - 1), coupling(i - 1),
                            coupling(j), rhs(i), rhs(j));
      RowPair& out = pairs_[t];
      for (int e = 0; e < 4; ++e) out.c[e] = _mm_mul_pd(prev.s, prev.c[e]);
      for (int e = 0; e < 6; ++e) out.r[e] = _mm_mul_pd(prev.s, prev.r.e[e]);
    }
  }
  General c_odd{};
  Rhs r_odd{};
  const int odd = m - 1 - top;  // the bottom chain's extra row, if bottom > top
  if (bottom > top) {
    const Sym d = diag(odd), away = coupling(odd);
    General piv{d.xx, d.xy, d.xy, d.yy};
    r_odd = rhs(odd);
    if (odd < m - 1) {
      piv = minus_product(d, away, lane(pairs_[top - 1].c, 1));
      subtract(r_odd, away, lane(pairs_[top - 1].r, 1));
    }
    const General inv = inverse(piv);
    c_odd = times(inv, coupling(odd - 1));
    r_odd = times(inv, r_odd);
  }
  // Row k from both sides, then outwards.
  const Sym dk = diag(k);
  General piv{dk.xx, dk.xy, dk.xy, dk.yy};
  Rhs r_mid = rhs(k);
  if (k > 1) {
    piv = minus_product(piv, coupling(k - 1), lane(pairs_[top - 1].c, 0));
    subtract(r_mid, coupling(k - 1), lane(pairs_[top - 1].r, 0));
  }
  if (k < m - 1) {
    const bool alone = bottom > top;
    piv = minus_product(piv, coupling(k), alone ? c_odd : lane(pairs_[top - 1].c, 1));
    subtract(r_mid, coupling(k), alone ? r_odd : lane(pairs_[top - 1].r, 1));
  }
  r_mid = times(inverse(piv), r_mid);
  if (bottom > top) subtract(r_odd, c_odd, r_mid);
  // The way back, both chains at once: r -= C r_prev.
  {
    Rhs2 prev = pack(r_mid, bottom > top ? r_odd : r_mid);
    for (int t = top; t-- > 0;) {
      RowPair& row = pairs_[t];
      for (int col = 0; col < 3; ++col) {
        const __m128d u = prev.e[col], w = prev.e[3 + col];
        prev.e[col] = _mm_sub_pd(row.r[col], madd(row.c[0], u, _mm_mul_pd(row.c[1], w)));
        prev.e[3 + col] = _mm_sub_pd(row.r[3 + col], madd(row.c[2], u, _mm_mul_pd(row.c[3], w)));
      }
      for (int e = 0; e < 6; ++e) row.r[e] = prev.e[e];
    }
  }
  // Row 0: (D_0 - B_0 Z_1 - B_{m-1} Z_{m-1}) x_0 = r_0 - B_0 y_1 - B_{m-1} y_{m-1}, with
  // y_i = Y_i - Z_i x_0 (Y column 0, Z columns 1-2).
  const Rhs r1 = top > 0 ? lane(pairs_[0].r, 0) : r_mid;
  const Rhs rl = top > 0 ? lane(pairs_[0].r, 1) : bottom > top ? r_odd : r_mid;
  auto z = [](const Rhs& r) { return General{r[1], r[2], r[4], r[5]}; };
  const General s0 = minus_product(minus_product(diag(0), b0, z(r1)), bl, z(rl));
  const double ax =
      rx[cells_[0]] - (b0.xx * r1[0] + b0.xy * r1[3]) - (bl.xx * rl[0] + bl.xy * rl[3]);
  const double ay =
      ry[cells_[0]] - (b0.xy * r1[0] + b0.yy * r1[3]) - (bl.xy * rl[0] + bl.yy * rl[3]);
  const General si = inverse(s0);
  const double x0 = si[0] * ax + si[1] * ay, y0 = si[2] * ax + si[3] * ay;
  x[cells_[0]] = x0;
  y[cells_[0]] = y0;
  auto put = [&](int i, const Rhs& r) {
    x[cells_[i]] = r[0] - (r[1] * x0 + r[2] * y0);
    y[cells_[i]] = r[3] - (r[4] * x0 + r[5] * y0);
  };
  const __m128d vx0 = _mm_set1_pd(x0), vy0 = _mm_set1_pd(y0);
  for (int t = 0; t < top; ++t) {
    const __m128d* r = pairs_[t].r;
    const __m128d vx = _mm_sub_pd(r[0], madd(r[1], vx0, _mm_mul_pd(r[2], vy0)));
    const __m128d vy = _mm_sub_pd(r[3], madd(r[4], vx0, _mm_mul_pd(r[5], vy0)));
    const int i = cells_[1 + t], j = cells_[m - 1 - t];
    _mm_storel_pd(&x[i], vx);
    _mm_storeh_pd(&x[j], vx);
    _mm_storel_pd(&y[i], vy);
    _mm_storeh_pd(&y[j], vy);
  }
  put(k, r_mid);
  if (bottom > top) put(odd, r_odd);
}

}  // namespace animat
