#include "physics_native/native_outline_solve.h"

#include <utility>

namespace animat {
namespace {

// Symmetric 2x2 blocks [xx xy; xy yy] as three numbers.
using Sym = std::array<double, 3>;

Sym inverse(const Sym& m) {
  const double inv_det = 1.0 / (m[0] * m[2] - m[1] * m[1]);
  return {inv_det * m[2], -inv_det * m[1], inv_det * m[0]};
}

__m128d both(double lane0, double lane1) {
  return _mm_set_pd(lane1, lane0);
}
__m128d madd(__m128d a, __m128d b, __m128d c) {  // a b + c (fused where the target has FMA)
  return _mm_add_pd(_mm_mul_pd(a, b), c);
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
  pair_leaves();
  usable_ = true;
  return true;
}

// Two consecutive leaves are independent when neither folds into the other nor both into the
// same parent. A pair whose cells are the previous pair's parents (lane for lane, after a swap
// if need be) carries: a path of cells from both ends is then a run of carrying pairs.
void OutlineElimination::pair_leaves() {
  steps_.clear();
  for (std::size_t i = 0; i < leaves_.size();) {
    const bool pair = i + 1 < leaves_.size() && leaves_[i + 1].cell != leaves_[i].parent &&
                      leaves_[i + 1].parent != leaves_[i].parent;
    Step step{static_cast<int>(i), pair, false};
    if (pair && !steps_.empty() && steps_.back().pair) {
      const Leaf &p0 = leaves_[steps_.back().first], &p1 = leaves_[steps_.back().first + 1];
      if (leaves_[i].cell == p1.parent && leaves_[i + 1].cell == p0.parent)
        std::swap(leaves_[i], leaves_[i + 1]);
      step.carry = leaves_[i].cell == p0.parent && leaves_[i + 1].cell == p1.parent;
    }
    steps_.push_back(step);
    i += pair ? 2 : 1;
  }
}

void OutlineElimination::solve(const Eigen::ArrayXd& dxx, const Eigen::ArrayXd& dxy,
                               const Eigen::ArrayXd& dyy, const Eigen::ArrayXd& gxx,
                               const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy,
                               const Eigen::ArrayXd& rx, const Eigen::ArrayXd& ry,
                               Eigen::ArrayXd& x, Eigen::ArrayXd& y) {
  if (leaves_.empty() && roots_.empty()) {  // a ring: nothing to reduce first
    cycle_.solve(dxx, dxy, dyy, gxx, gxy, gyy, rx, ry, x, y);
    return;
  }
  dxx_ = dxx;
  dxy_ = dxy;
  dyy_ = dyy;
  rx_ = rx;
  ry_ = ry;
  // Fold each leaf into its parent: D_p -= B D_l^-1 B, r_p -= B D_l^-1 r_l (B = hm G_e). With
  // D_l^-1 = adj(D_l) / det, the products with the adjugate run while det and its reciprocal
  // are computed: the chain from one leaf to the next (a path of cells is one chain) is a
  // determinant, a division and one multiply-add. Independent leaves go in pairs, one per
  // vector lane; a pair's folds stay in registers when the next pair's cells are its parents.
  Fold carried{};
  for (std::size_t s = 0; s < steps_.size(); ++s) {
    const Step& step = steps_[s];
    if (!step.pair) {
      fold_leaf(step.first, gxx, gxy, gyy);
      continue;
    }
    const bool carry_out = s + 1 < steps_.size() && steps_[s + 1].carry;
    carried = fold_pair(step, step.carry ? &carried : nullptr, carry_out, gxx, gxy, gyy);
  }
  for (const int c : roots_) {
    const Sym inv = inverse({dxx_[c], dxy_[c], dyy_[c]});
    x[c] = inv[0] * rx_[c] + inv[1] * ry_[c];
    y[c] = inv[1] * rx_[c] + inv[2] * ry_[c];
  }
  if (cycle_.usable()) cycle_.solve(dxx_, dxy_, dyy_, gxx, gxy, gyy, rx_, ry_, x, y);
  // Back in reverse order: x_l = D_l^-1 (r_l - B x_p); a pair's parents' x from registers when
  // they were the next pair's cells.
  __m128d px = _mm_setzero_pd(), py = _mm_setzero_pd();
  for (std::size_t s = steps_.size(); s-- > 0;) {
    const Step& step = steps_[s];
    if (!step.pair) {
      const auto [c, p, k] = leaves_[step.first];
      const Sym& inv = inverse_[step.first];
      const double sx = rx_[c] - (gxx[k] * x[p] + gxy[k] * y[p]);
      const double sy = ry_[c] - (gxy[k] * x[p] + gyy[k] * y[p]);
      x[c] = inv[0] * sx + inv[1] * sy;
      y[c] = inv[1] * sx + inv[2] * sy;
      continue;
    }
    const Leaf &l0 = leaves_[step.first], &l1 = leaves_[step.first + 1];
    const bool carry_in = s + 1 < steps_.size() && steps_[s + 1].carry;
    if (!carry_in) {
      px = both(x[l0.parent], x[l1.parent]);
      py = both(y[l0.parent], y[l1.parent]);
    }
    const __m128d bxx = both(gxx[l0.edge], gxx[l1.edge]), bxy = both(gxy[l0.edge], gxy[l1.edge]);
    const __m128d byy = both(gyy[l0.edge], gyy[l1.edge]);
    const __m128d sx =
        _mm_sub_pd(both(rx_[l0.cell], rx_[l1.cell]), madd(bxx, px, _mm_mul_pd(bxy, py)));
    const __m128d sy =
        _mm_sub_pd(both(ry_[l0.cell], ry_[l1.cell]), madd(bxy, px, _mm_mul_pd(byy, py)));
    const Sym &i0 = inverse_[step.first], &i1 = inverse_[step.first + 1];
    const __m128d ixx = both(i0[0], i1[0]), ixy = both(i0[1], i1[1]), iyy = both(i0[2], i1[2]);
    px = madd(ixx, sx, _mm_mul_pd(ixy, sy));
    py = madd(ixy, sx, _mm_mul_pd(iyy, sy));
    _mm_storel_pd(&x[l0.cell], px);
    _mm_storeh_pd(&x[l1.cell], px);
    _mm_storel_pd(&y[l0.cell], py);
    _mm_storeh_pd(&y[l1.cell], py);
  }
}

void OutlineElimination::fold_leaf(int i, const Eigen::ArrayXd& gxx, const Eigen::ArrayXd& gxy,
                                   const Eigen::ArrayXd& gyy) {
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

// fold_leaf for the two leaves of a pair, lane by lane (inlined into the loop, so that the
// carried folds stay in registers). in: the previous pair's folds into
// this pair's cells (held back from memory); out: whether to hold this pair's folds back too
// (returned) instead of subtracting them from the parents in memory. The cells' reduced right-
// hand sides are stored for the way back.
__attribute__((always_inline)) inline OutlineElimination::Fold OutlineElimination::fold_pair(
    const Step& step, const Fold* in, bool out, const Eigen::ArrayXd& gxx,
    const Eigen::ArrayXd& gxy, const Eigen::ArrayXd& gyy) {
  const Leaf &l0 = leaves_[step.first], &l1 = leaves_[step.first + 1];
  const int c0 = l0.cell, c1 = l1.cell;
  __m128d a = both(dxx_[c0], dxx_[c1]), b = both(dxy_[c0], dxy_[c1]);
  __m128d d = both(dyy_[c0], dyy_[c1]), rx = both(rx_[c0], rx_[c1]);
  __m128d ry = both(ry_[c0], ry_[c1]);
  if (in) {  // D -= s K, r -= s K_r: one multiply-add after the previous pair's 1 / det
    a = _mm_sub_pd(a, _mm_mul_pd(in->s, in->xx));
    b = _mm_sub_pd(b, _mm_mul_pd(in->s, in->xy));
    d = _mm_sub_pd(d, _mm_mul_pd(in->s, in->yy));
    rx = _mm_sub_pd(rx, _mm_mul_pd(in->s, in->rx));
    ry = _mm_sub_pd(ry, _mm_mul_pd(in->s, in->ry));
    _mm_storel_pd(&rx_[c0], rx);
    _mm_storeh_pd(&rx_[c1], rx);
    _mm_storel_pd(&ry_[c0], ry);
    _mm_storeh_pd(&ry_[c1], ry);
  }
  const __m128d inv_det =
      _mm_div_pd(_mm_set1_pd(1.0), _mm_sub_pd(_mm_mul_pd(a, d), _mm_mul_pd(b, b)));
  const __m128d bxx = both(gxx[l0.edge], gxx[l1.edge]), bxy = both(gxy[l0.edge], gxy[l1.edge]);
  const __m128d byy = both(gyy[l0.edge], gyy[l1.edge]);
  const __m128d wxx = _mm_sub_pd(_mm_mul_pd(bxx, d), _mm_mul_pd(bxy, b));
  const __m128d wxy = _mm_sub_pd(_mm_mul_pd(bxy, a), _mm_mul_pd(bxx, b));
  const __m128d wyx = _mm_sub_pd(_mm_mul_pd(bxy, d), _mm_mul_pd(byy, b));
  const __m128d wyy = _mm_sub_pd(_mm_mul_pd(byy, a), _mm_mul_pd(bxy, b));
  Fold f;
  f.xx = madd(wxx, bxx, _mm_mul_pd(wxy, bxy));
  f.xy = madd(wxx, bxy, _mm_mul_pd(wxy, byy));
  f.yy = madd(wyx, bxy, _mm_mul_pd(wyy, byy));
  f.rx = madd(wxx, rx, _mm_mul_pd(wxy, ry));
  f.ry = madd(wyx, rx, _mm_mul_pd(wyy, ry));
  f.s = inv_det;
  const __m128d ixx = _mm_mul_pd(inv_det, d), iyy = _mm_mul_pd(inv_det, a);
  const __m128d ixy = _mm_sub_pd(_mm_setzero_pd(), _mm_mul_pd(inv_det, b));
  for (int lane = 0; lane < 2; ++lane) {
    Sym& inv = inverse_[step.first + lane];
    _mm_store_sd(&inv[0], lane ? _mm_unpackhi_pd(ixx, ixx) : ixx);
    _mm_store_sd(&inv[1], lane ? _mm_unpackhi_pd(ixy, ixy) : ixy);
    _mm_store_sd(&inv[2], lane ? _mm_unpackhi_pd(iyy, iyy) : iyy);
  }
  if (!out) {
    const int p0 = l0.parent, p1 = l1.parent;
    for (const auto& [to, v] :
         {std::pair{&dxx_, f.xx}, std::pair{&dxy_, f.xy}, std::pair{&dyy_, f.yy},
          std::pair{&rx_, f.rx}, std::pair{&ry_, f.ry}}) {
      const __m128d sv = _mm_mul_pd(f.s, v);
      (*to)[p0] -= _mm_cvtsd_f64(sv);
      (*to)[p1] -= _mm_cvtsd_f64(_mm_unpackhi_pd(sv, sv));
    }
  }
  return f;
}

}  // namespace animat
