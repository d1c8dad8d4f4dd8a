#include "physics_native/native_cycle_solve.h"

#include <Eigen/LU>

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

void OutlineCycle::solve(const Eigen::ArrayXd& dxx, const Eigen::ArrayXd& dxy,
                         const Eigen::ArrayXd& dyy, const Eigen::ArrayXd& gxx,
                         const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy,
                         const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry, Eigen::ArrayXd& x,
                         Eigen::ArrayXd& y) {
  const int m = static_cast<int>(cells_.size());
  auto diag = [&](int i) {
    const int c = cells_[i];
    return (Block() << dxx[c], dxy[c], dxy[c], dyy[c]).finished();
  };
  auto coupling = [&](int i) {  // between c_i and c_{i+1}
    const int k = edges_[i];
    return (Block() << gxx[k], gxy[k], gxy[k], gyy[k]).finished();
  };
  // Chain 1 .. m-1 with x_0 moved to the right: rows 1 and m-1 carry -B x_0.
  // Column 0 of each Rhs is the right-hand side, columns 1-2 the coefficients of x_0.
  const Block b0 = coupling(0), bl = coupling(m - 1);
  for (int i = 1; i < m; ++i) {
    r_[i].setZero();
    r_[i](0, 0) = rx[cells_[i]];
    r_[i](1, 0) = ry[cells_[i]];
  }
  r_[1].rightCols<2>() += b0;
  r_[m - 1].rightCols<2>() += bl;
  // Forward sweep.
  Block piv = diag(1);
  Block inv = piv.inverse();
  c_[1] = inv * coupling(1);
  r_[1] = inv * r_[1];
  for (int i = 2; i < m; ++i) {
    const Block sub = coupling(i - 1);
    piv = diag(i) - sub * c_[i - 1];
    inv = piv.inverse();
    if (i < m - 1) c_[i] = inv * coupling(i);
    r_[i] = inv * (r_[i] - sub * r_[i - 1]);
  }
  // Back substitution: x_i = y_i - Z_i x_0 held in r_[i].
  for (int i = m - 2; i >= 1; --i) r_[i] -= c_[i] * r_[i + 1];
  // Row 0: (D_0 - B_0 Z_1 - B_{m-1} Z_{m-1}) x_0 = r_0 - B_0 y_1 - B_{m-1} y_{m-1}.
  const Block s = diag(0) - b0 * r_[1].rightCols<2>() - bl * r_[m - 1].rightCols<2>();
  const Eigen::Vector2d rhs0 =
      Eigen::Vector2d(rx[cells_[0]], ry[cells_[0]]) - b0 * r_[1].col(0) - bl * r_[m - 1].col(0);
  const Eigen::Vector2d x0 = s.inverse() * rhs0;
  x[cells_[0]] = x0[0];
  y[cells_[0]] = x0[1];
  for (int i = 1; i < m; ++i) {
    const Eigen::Vector2d xi = r_[i].col(0) - r_[i].rightCols<2>() * x0;
    x[cells_[i]] = xi[0];
    y[cells_[i]] = xi[1];
  }
}

}  // namespace animat
