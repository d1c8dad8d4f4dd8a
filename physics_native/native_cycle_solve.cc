#include "physics_native/native_cycle_solve.h"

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
  // chains of divisions, half as long as one): above k, y_i = T_i - C_i y_{i+1}; below,
  // y_i = S_i - E_i y_{i-1}. c_ holds C (i < k) and E (i > k), r_ holds T and S.
  const int k = m / 2;
  auto eliminate = [&](int i, int from, const Sym& towards, const Sym& away) {
    const Sym d = diag(i);
    General piv{d.xx, d.xy, d.xy, d.yy};
    if (from >= 0) {
      piv = minus_product(d, away, c_[from]);
      subtract(r_[i], away, r_[from]);
    }
    const General inv = inverse(piv);
    c_[i] = times(inv, towards);
    r_[i] = times(inv, r_[i]);
  };
  for (int t = 0;; ++t) {
    const int i = 1 + t, j = m - 1 - t;
    const bool top = i<k, bottom = j> k;
    if (!top && !bottom) break;
    if (top) eliminate(i, i > 1 ? i - 1 : -1, coupling(i), coupling(i - 1));
    if (bottom) eliminate(j, j < m - 1 ? j + 1 : -1, coupling(j - 1), coupling(j));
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
  for (int t = 1;; ++t) {
    const int i = k - t, j = k + t;
    const bool top = i >= 1, bottom = j <= m - 1;
    if (!top && !bottom) break;
    if (top) subtract(r_[i], c_[i], r_[i + 1]);
    if (bottom) subtract(r_[j], c_[j], r_[j - 1]);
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
