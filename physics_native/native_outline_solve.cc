#include "physics_native/native_outline_solve.h"

namespace animat {
namespace {

// Symmetric 2x2 blocks [xx xy; xy yy] as three numbers.
using Sym = std::array<double, 3>;

Sym inverse(const Sym& m) {
  const double inv_det = 1.0 / (m[0] * m[2] - m[1] * m[1]);
  return {inv_det * m[2], -inv_det * m[1], inv_det * m[0]};
}

}  // namespace

bool OutlineElimination::prepare(const ForceWorkspace& ws, int num_cells) {
  usable_ = false;
  leaves_.clear();
  roots_.clear();
  const int no = static_cast<int>(ws.outline.size());
  if (no == 0) return false;  // nothing couples: the cell blocks are the solution
  std::vector<std::vector<int>> edges_at(num_cells);  // outline indices touching each cell
  for (int k = 0; k < no; ++k) {
    edges_at[ws.a[ws.outline[k]]].push_back(k);
    edges_at[ws.b[ws.outline[k]]].push_back(k);
  }
  std::vector<int> degree(num_cells);
  std::vector<bool> removed(no, false), eliminated(num_cells, false);
  std::vector<int> queue;
  for (int c = 0; c < num_cells; ++c) {
    degree[c] = static_cast<int>(edges_at[c].size());
    if (degree[c] == 1) queue.push_back(c);
  }
  for (std::size_t q = 0; q < queue.size(); ++q) {
    const int c = queue[q];
    if (degree[c] != 1) continue;  // its last neighbour was eliminated first: a root
    int k = -1;
    for (const int e : edges_at[c])
      if (!removed[e]) k = e;
    const int parent = ws.a[ws.outline[k]] == c ? ws.b[ws.outline[k]] : ws.a[ws.outline[k]];
    leaves_.push_back({c, parent, k});
    removed[k] = true;
    eliminated[c] = true;
    degree[c] = 0;
    if (--degree[parent] == 1) queue.push_back(parent);
  }
  std::vector<int> core;
  for (int k = 0; k < no; ++k)
    if (!removed[k]) core.push_back(k);
  for (int c = 0; c < num_cells; ++c)
    if (!edges_at[c].empty() && degree[c] == 0 && !eliminated[c]) roots_.push_back(c);
  const bool cycle = cycle_.prepare(ws, core, num_cells);  // false, too, for no core
  if (!core.empty() && !cycle) return false;
  for (Eigen::ArrayXd* v : {&dxx_, &dxy_, &dyy_, &rx_, &ry_}) v->setZero(num_cells);
  inverse_.resize(leaves_.size());
  usable_ = true;
  return true;
}

void OutlineElimination::solve(const Eigen::ArrayXd& dxx, const Eigen::ArrayXd& dxy,
                               const Eigen::ArrayXd& dyy, const Eigen::ArrayXd& gxx,
                               const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy,
                               const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry,
                               Eigen::ArrayXd& x, Eigen::ArrayXd& y) {
  dxx_ = dxx;
  dxy_ = dxy;
  dyy_ = dyy;
  rx_ = rx;
  ry_ = ry;
  // Fold each leaf into its parent: D_p -= B D_l^-1 B, r_p -= B D_l^-1 r_l (B = hm G_e). With
  // D_l^-1 = adj(D_l) / det, the products with the adjugate run while det and its reciprocal
  // are computed: the chain from one leaf to the next (a path of cells is one chain) is a
  // determinant, a division and one multiply-add.
  for (std::size_t i = 0; i < leaves_.size(); ++i) {
    const auto [c, p, k] = leaves_[i];
    const double a = dxx_[c], b = dxy_[c], d = dyy_[c];
    const double inv_det = 1.0 / (a * d - b * b);
    const double bxx = gxx[k], bxy = gxy[k], byy = gyy[k];
    // W = B adj(D_l) (not symmetric), then W B (symmetric) and W r_l.
    const double wxx = bxx * d - bxy * b, wxy = bxy * a - bxx * b;
    const double wyx = bxy * d - byy * b, wyy = byy * a - bxy * b;
    const double kxx = wxx * bxx + wxy * bxy, kxy = wxx * bxy + wxy * byy;
    const double kyy = wyx * bxy + wyy * byy;
    const double sx = wxx * rx_[c] + wxy * ry_[c], sy = wyx * rx_[c] + wyy * ry_[c];
    dxx_[p] -= inv_det * kxx;
    dxy_[p] -= inv_det * kxy;
    dyy_[p] -= inv_det * kyy;
    rx_[p] -= inv_det * sx;
    ry_[p] -= inv_det * sy;
    inverse_[i] = {inv_det * d, -inv_det * b, inv_det * a};
  }
  for (const int c : roots_) {
    const Sym inv = inverse({dxx_[c], dxy_[c], dyy_[c]});
    x[c] = inv[0] * rx_[c] + inv[1] * ry_[c];
    y[c] = inv[1] * rx_[c] + inv[2] * ry_[c];
  }
  if (cycle_.usable()) cycle_.solve(dxx_, dxy_, dyy_, gxx, gxy, gyy, rx_, ry_, x, y);
  // Back in reverse order: x_l = D_l^-1 (r_l - B x_p).
  for (std::size_t i = leaves_.size(); i-- > 0;) {
    const auto [c, p, k] = leaves_[i];
    const Sym& inv = inverse_[i];
    const double sx = rx_[c] - (gxx[k] * x[p] + gxy[k] * y[p]);
    const double sy = ry_[c] - (gxy[k] * x[p] + gyy[k] * y[p]);
    x[c] = inv[0] * sx + inv[1] * sy;
    y[c] = inv[1] * sx + inv[2] * sy;
  }
}

}  // namespace animat
