#include "physics_native/native_lanes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#if defined(__AVX512F__)
#include <immintrin.h>

namespace animat {
namespace {

constexpr int kLanes = 8;
constexpr int kMaxCells = 32;
constexpr int kNoChamber = 63;  // a pressure-table entry that stays 0

// Splits springs into groups of at most eight whose ends are all different cells, in few groups:
// the cells with most springs left bound how many groups remain, so each group takes, greedily,
// the springs whose ends have most springs left.
std::vector<std::vector<int>> matchings(const BodyScene& scene, std::vector<int> springs) {
  std::vector<int> left(scene.num_cells, 0);
  for (int e : springs) {
    ++left[scene.springs[e].a];
    ++left[scene.springs[e].b];
  }
  std::vector<std::vector<int>> groups;
  while (!springs.empty()) {
    auto weight = [&](int e) { return left[scene.springs[e].a] + left[scene.springs[e].b]; };
    std::stable_sort(springs.begin(), springs.end(),
                     [&](int x, int y) { return weight(x) > weight(y); });
    std::vector<int> group, rest;
    std::uint32_t used = 0;  // one bit per cell
    for (int e : springs) {
      const std::uint32_t ends = (1u << scene.springs[e].a) | (1u << scene.springs[e].b);
      if (group.size() < kLanes && !(used & ends)) {
        group.push_back(e);
        used |= ends;
      } else {
        rest.push_back(e);
      }
    }
    for (int e : group) {
      --left[scene.springs[e].a];
      --left[scene.springs[e].b];
    }
    groups.push_back(std::move(group));
    springs = std::move(rest);
  }
  return groups;
}

}  // namespace

bool SpringLanes::supports(const BodyScene& scene) {
  return scene.num_cells <= kMaxCells && scene.num_chambers() < kNoChamber;
}

void SpringLanes::prepare(const BodyScene& scene, const PhysicsParams& p) {
  num_cells_ = scene.num_cells;
  k_ = p.spring_k;
  c_ = p.spring_c;
  actuation_max_ = p.actuation_max;
  const int ns = scene.num_springs();
  // Outline springs first, in groups of their own: only those groups compute drag.
  std::vector<bool> on_outline(ns, false);
  for (int e : scene.outline) on_outline[e] = true;
  std::vector<int> outline_springs, inner_springs;
  for (int e = 0; e < ns; ++e) (on_outline[e] ? outline_springs : inner_springs).push_back(e);
  auto groups = matchings(scene, outline_springs);
  num_drag_groups_ = static_cast<int>(groups.size());
  // The drag groups' free lanes take inner springs (drag coefficients 0 there), so the inner
  // springs need fewer groups of their own.
  for (auto& g : groups) {
    std::uint32_t used = 0;
    for (int e : g) used |= (1u << scene.springs[e].a) | (1u << scene.springs[e].b);
    std::erase_if(inner_springs, [&](int e) {
      const std::uint32_t ends = (1u << scene.springs[e].a) | (1u << scene.springs[e].b);
      if (g.size() >= kLanes || (used & ends)) return false;
      g.push_back(e);
      used |= ends;
      return true;
    });
  }
  for (auto& g : matchings(scene, inner_springs)) groups.push_back(std::move(g));
  num_groups_ = static_cast<int>(groups.size());

  // Chambers: internal order by decreasing size, so that groups of eight are of similar size.
  const int nc = scene.num_chambers();
  std::vector<int> order(nc);
  std::iota(order.begin(), order.end(), 0);
  auto size_of = [&](int c) { return scene.chamber_start[c + 1] - scene.chamber_start[c]; };
  std::stable_sort(order.begin(), order.end(),
                   [&](int x, int y) { return size_of(x) > size_of(y); });
  std::vector<int> lane_of(nc);  // each chamber's lane
  for (int i = 0; i < nc; ++i) lane_of[order[i]] = i;
  std::vector<int> left(ns, kNoChamber), right(ns, kNoChamber);
  for (int c = 0; c < nc; ++c)
    for (int k = scene.chamber_start[c]; k < scene.chamber_start[c + 1]; ++k) {
      const int e = scene.chamber_edges[k];
      // The counter-clockwise loop runs a -> b when the chamber is on the spring's left.
      (scene.springs[e].a == scene.chamber_cells[k] ? left : right)[e] = lane_of[c];
    }

  const int lanes = num_groups_ * kLanes;
  spring_.assign(lanes, -1);
  rest_source_.assign(lanes, 0);
  a_.assign(lanes, 0);
  b_.assign(lanes, 0);
  left_.assign(lanes, kNoChamber);
  right_.assign(lanes, kNoChamber);
  for (auto* v : {&drag_t_, &drag_n_, &rest_, &rest0_, &ax_, &ay_, &bx_, &by_, &gxx_, &gxy_, &gyy_})
    v->assign(lanes, 0.0);
  scatter_idx_.assign(static_cast<std::size_t>(num_groups_) * 4 * kLanes, 0);
  scatter_hit_.assign(static_cast<std::size_t>(num_groups_) * 4, 0);
  for (int g = 0; g < num_groups_; ++g) {
    for (int l = 0; l < static_cast<int>(groups[g].size()); ++l) {
      const int e = groups[g][l], lane = g * kLanes + l;
      const int a = scene.springs[e].a, b = scene.springs[e].b;
      spring_[lane] = e;
      rest_source_[lane] = e;
      rest0_[lane] = scene.rest0[e];
      a_[lane] = a;
      b_[lane] = b;
      left_[lane] = left[e];
      right_[lane] = right[e];
      if (on_outline[e]) {
        drag_t_[lane] = p.drag_tangential;
        drag_n_[lane] = p.drag_normal;
      }
      for (const auto& [cell, source] : {std::pair{a, l}, std::pair{b, kLanes + l}}) {
        const int reg = cell / kLanes, slot = cell % kLanes;
        scatter_idx_[(g * 4 + reg) * kLanes + slot] = source;
        scatter_hit_[g * 4 + reg] |= static_cast<std::uint8_t>(1u << slot);
      }
    }
  }
  outline_lane_.assign(scene.outline.size(), 0);
  for (int lane = 0; lane < lanes; ++lane)
    for (std::size_t k = 0; k < scene.outline.size(); ++k)
      if (spring_[lane] == scene.outline[k]) outline_lane_[k] = lane;

  num_chamber_groups_ = (nc + kLanes - 1) / kLanes;
  chamber_size_.assign(num_chamber_groups_, 0);
  chamber_offset_.assign(num_chamber_groups_ + 1, 0);
  for (int i = 0; i < nc; ++i)
    chamber_size_[i / kLanes] = std::max(chamber_size_[i / kLanes], size_of(order[i]));
  for (int g = 0; g < num_chamber_groups_; ++g)
    chamber_offset_[g + 1] = chamber_offset_[g] + chamber_size_[g];
  corner_.assign(static_cast<std::size_t>(chamber_offset_.back()) * kLanes, 0);
  const int chamber_lanes = num_chamber_groups_ * kLanes;
  half_kp_.assign(chamber_lanes, 0.0);
  half_inv_target_.assign(chamber_lanes, 0.0);
  area0_.assign(chamber_lanes, 1.0);
  for (int i = 0; i < nc; ++i) {
    const int c = order[i], g = i / kLanes, l = i % kLanes, begin = scene.chamber_start[c];
    for (int m = 0; m < chamber_size_[g]; ++m) {
      const int k = m < size_of(c) ? begin + m : begin;
      corner_[(chamber_offset_[g] + m) * kLanes + l] = scene.chamber_cells[k];
    }
    half_kp_[i] = 0.5 * p.pressure_k;
    area0_[i] = scene.chamber_area0[c];
  }
  // Each chamber's edges, slot by slot like the corners, for s.
  edge_.assign(corner_.size(), 0);
  edge_inv_rest0_.assign(corner_.size(), 0.0);
  corner_weight_.assign(corner_.size(), 0.0);
  inv_count_.assign(chamber_lanes, 0.0);
  scale_offset_.assign(chamber_lanes, 1.0);
  edge_weight_.assign(chamber_lanes, 0.0);
  for (int i = 0; i < nc; ++i) {
    const int c = order[i], g = i / kLanes, l = i % kLanes, begin = scene.chamber_start[c];
    const int size = size_of(c);
    auto slot = [&](int m) { return (chamber_offset_[g] + m) * kLanes + l; };
    for (int m = 0; m < size; ++m) {
      // Edge m runs from corner m to corner m + 1.
      const int e = scene.chamber_edges[begin + m];
      edge_[slot(m)] = e;
      edge_inv_rest0_[slot(m)] = scene.rest0[e] > 0 ? 1.0 / scene.rest0[e] : 0.0;
      if (scene.rest0[e] > 0) {
        corner_weight_[slot(m)] += 1.0;
        corner_weight_[slot((m + 1) % size)] += 1.0;
        edge_weight_[i] += 1.0;
      }
    }
    inv_count_[i] = 1.0 / size;
    scale_offset_[i] = 0.0;
  }
  set_rest_lengths(scene.rest0);
}

namespace {

using Cells = LaneCells;

Cells load_cells(const double* p, int n) {
  Cells t;
  for (int k = 0; k < 4; ++k) {
    const int left = n - kLanes * k;
    const __mmask8 m = left >= kLanes ? 0xFF
                       : left <= 0    ? 0
                                      : static_cast<__mmask8>((1u << left) - 1);
    t.r[k] = _mm512_maskz_loadu_pd(m, p + kLanes * k);
  }
  return t;
}

void store_cells(const Cells& t, double* p, int n) {
  for (int k = 0; k < 4; ++k) {
    const int left = n - kLanes * k;
    if (left <= 0) break;
    const __mmask8 m = left >= kLanes ? 0xFF : static_cast<__mmask8>((1u << left) - 1);
    _mm512_mask_storeu_pd(p + kLanes * k, m, t.r[k]);
  }
}

// Entries idx (0..31) of a cell quantity; high = idx >= 16 (bit 4), computed once per index.
__m512d lookup(const Cells& t, __m512i idx, __mmask8 high) {
  const __m512d lo = _mm512_permutex2var_pd(t.r[0], idx, t.r[1]);
  const __m512d hi = _mm512_permutex2var_pd(t.r[2], idx, t.r[3]);
  return _mm512_mask_blend_pd(high, lo, hi);
}

__mmask8 bit(__m512i idx, long long b) {
  return _mm512_test_epi64_mask(idx, _mm512_set1_epi64(b));
}

// Entries idx (0..63) of the pressure table, eight registers.
__m512d lookup64(const __m512d* p, __m512i idx) {
  const __mmask8 b4 = bit(idx, 16), b5 = bit(idx, 32);
  const __m512d q0 = _mm512_mask_blend_pd(b4, _mm512_permutex2var_pd(p[0], idx, p[1]),
                                          _mm512_permutex2var_pd(p[2], idx, p[3]));
  const __m512d q1 = _mm512_mask_blend_pd(b4, _mm512_permutex2var_pd(p[4], idx, p[5]),
                                          _mm512_permutex2var_pd(p[6], idx, p[7]));
  return _mm512_mask_blend_pd(b5, q0, q1);
}

__m512i load_index(const std::int64_t* p) {
  return _mm512_loadu_si512(p);
}

__m512d abs(__m512d v) {
  return _mm512_abs_pd(v);
}

// 1 / sqrt(v) for v > 0: y <- y (3/2 - v/2 y^2), each step doubling the correct bits (14, 28, 56).
__m512d inverse_sqrt(__m512d v) {
  const __m512d h = _mm512_mul_pd(_mm512_set1_pd(0.5), v), three_halves = _mm512_set1_pd(1.5);
  __m512d y = _mm512_rsqrt14_pd(v);
  for (int i = 0; i < 2; ++i)
    y = _mm512_mul_pd(y, _mm512_fnmadd_pd(_mm512_mul_pd(h, y), y, three_halves));
  return y;
}

}  // namespace

// Chamber group g's 1 / (2 A0 s^2) from its sums of L_rest / L0 (s = ratio / number of edges;
// padding lanes s = 1).
inline void SpringLanes::store_target(int g, __m512d ratio) {
  const int o = g * kLanes;
  const __m512d scale = _mm512_fmadd_pd(ratio, _mm512_loadu_pd(inv_count_.data() + o),
                                        _mm512_loadu_pd(scale_offset_.data() + o));
  const __m512d target =
      _mm512_mul_pd(_mm512_loadu_pd(area0_.data() + o), _mm512_mul_pd(scale, scale));
  _mm512_storeu_pd(half_inv_target_.data() + o, _mm512_div_pd(_mm512_set1_pd(0.5), target));
}

__attribute__((optimize("no-tree-vectorize"))) void SpringLanes::set_rest_lengths(
    std::span<const double> rest) {
  // Scalar loads, kept scalar (no-tree-vectorize): hardware gathers measured no faster here on
  // this project's CPU. Padding lanes read spring 0: with both ends on one cell their force is
  // 0 whatever the length.
  const double* __restrict from = rest.data();
  double* __restrict to = rest_.data();
  for (std::size_t lane = 0; lane < rest_source_.size(); ++lane)
    to[lane] = from[rest_source_[lane]];
  // p / 2 = (k_p / 2) (1 - A / (A0 s^2)), s the mean L_rest / L0 over the chamber's edges
  // (padding edges have 1 / L0 = 0, padding lanes s = 1 and k_p = 0).
  for (int g = 0; g < num_chamber_groups_; ++g) {
    alignas(64) double ratio[kLanes] = {};
    for (int m = chamber_offset_[g]; m < chamber_offset_[g + 1]; ++m) {
      const int* edge = edge_.data() + m * kLanes;
      const double* inv0 = edge_inv_rest0_.data() + m * kLanes;
      for (int l = 0; l < kLanes; ++l) ratio[l] += from[edge[l]] * inv0[l];
    }
    store_target(g, _mm512_load_pd(ratio));
  }
}

void SpringLanes::set_actuation(std::span<const double> act) {
  const Cells a = load_cells(act.data(), num_cells_);
  const __m512d one = _mm512_set1_pd(1.0), amax = _mm512_set1_pd(actuation_max_);
  const std::int64_t *ends_a = a_.data(), *ends_b = b_.data();
  const double* rest0 = rest0_.data();
  double* rest = rest_.data();
  const int groups = num_groups_;
  for (int g = 0; g < groups; ++g) {
    const int o = g * kLanes;
    const __m512i ia = load_index(ends_a + o), ib = load_index(ends_b + o);
    const __m512d sum = _mm512_add_pd(lookup(a, ia, bit(ia, 16)), lookup(a, ib, bit(ib, 16)));
    _mm512_storeu_pd(rest + o,
                     _mm512_mul_pd(_mm512_fmadd_pd(amax, sum, one), _mm512_loadu_pd(rest0 + o)));
  }
  // Around a chamber, sum over edges of (act_a + act_b) = sum over corners of weight * act.
  for (int g = 0; g < num_chamber_groups_; ++g) {
    __m512d sum = _mm512_setzero_pd();
    for (int m = chamber_offset_[g]; m < chamber_offset_[g + 1]; ++m) {
      const __m512i im = load_index(corner_.data() + m * kLanes);
      sum = _mm512_fmadd_pd(_mm512_loadu_pd(corner_weight_.data() + m * kLanes),
                            lookup(a, im, bit(im, 16)), sum);
    }
    store_target(g, _mm512_fmadd_pd(amax, sum, _mm512_loadu_pd(edge_weight_.data() + g * kLanes)));
  }
}

void SpringLanes::lane_forces(const BodyState& s) {
  const int n = num_cells_;
  const Cells x = load_cells(s.x.data(), n), y = load_cells(s.y.data(), n);
  const Cells vx = load_cells(s.vx.data(), n), vy = load_cells(s.vy.data(), n);

  // Chamber pressures / 2 from each chamber's area, summed around its corners.
  __m512d pressure[8];
  for (__m512d& r : pressure) r = _mm512_setzero_pd();
  for (int g = 0; g < num_chamber_groups_; ++g) {
    const std::int64_t* corner = corner_.data() + chamber_offset_[g] * kLanes;
    const __m512i i0 = load_index(corner);
    const __mmask8 h0 = bit(i0, 16);
    const __m512d x0 = lookup(x, i0, h0), y0 = lookup(y, i0, h0);
    __m512d xp = x0, yp = y0, twice = _mm512_setzero_pd();
    for (int m = 1; m < chamber_size_[g]; ++m) {
      const __m512i im = load_index(corner + m * kLanes);
      const __mmask8 hm = bit(im, 16);
      const __m512d xm = lookup(x, im, hm), ym = lookup(y, im, hm);
      twice = _mm512_add_pd(twice, _mm512_fmsub_pd(xp, ym, _mm512_mul_pd(xm, yp)));
      xp = xm;
      yp = ym;
    }
    twice = _mm512_add_pd(twice, _mm512_fmsub_pd(xp, y0, _mm512_mul_pd(x0, yp)));
    const __m512d hk = _mm512_loadu_pd(half_kp_.data() + g * kLanes);
    const __m512d ht = _mm512_loadu_pd(half_inv_target_.data() + g * kLanes);
    pressure[g] = _mm512_fnmadd_pd(_mm512_mul_pd(hk, ht), twice, hk);
  }

  // Per group of springs: spring force s on end a (-s on b); the shared part (drag, and the
  // pressure difference across the edge along (dy, -dx)) on both.
  const __m512d k = _mm512_set1_pd(k_), c = _mm512_set1_pd(c_), half = _mm512_set1_pd(0.5);
  const __m512d zero = _mm512_setzero_pd();
  const bool chambers = num_chamber_groups_ > 0;
  // The arrays as local pointers: the vector stores may alias anything, so members read
  // through `this` would be reloaded after each.
  const std::int64_t *a = a_.data(), *b = b_.data(), *left = left_.data(), *right = right_.data();
  const double *rest = rest_.data(), *drag_t = drag_t_.data(), *drag_n = drag_n_.data();
  double *ax = ax_.data(), *ay = ay_.data(), *bx = bx_.data(), *by = by_.data();
  double *gxx = gxx_.data(), *gxy = gxy_.data(), *gyy = gyy_.data();
  const int groups = num_groups_, drag_groups = num_drag_groups_;
  for (int g = 0; g < groups; ++g) {
    const int o = g * kLanes;
    const __m512i ia = load_index(a + o), ib = load_index(b + o);
    const __mmask8 ha = bit(ia, 16), hb = bit(ib, 16);
    const __m512d xa = lookup(x, ia, ha), ya = lookup(y, ia, ha);
    const __m512d xb = lookup(x, ib, hb), yb = lookup(y, ib, hb);
    const __m512d vxa = lookup(vx, ia, ha), vya = lookup(vy, ia, ha);
    const __m512d vxb = lookup(vx, ib, hb), vyb = lookup(vy, ib, hb);
    const __m512d dx = _mm512_sub_pd(xb, xa), dy = _mm512_sub_pd(yb, ya);
    const __m512d d2 = _mm512_fmadd_pd(dx, dx, _mm512_mul_pd(dy, dy));
    // 1 / length without the divider (its throughput, not the arithmetic, bounded this loop):
    // a 14-bit estimate and two Newton steps, to about one unit in the last place. A
    // zero-length spring has no direction and so exerts nothing.
    const __m512d inv =
        _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(d2, zero, _CMP_GT_OQ), inverse_sqrt(d2));
    const __m512d len = _mm512_mul_pd(d2, inv);
    const __m512d tx = _mm512_mul_pd(dx, inv), ty = _mm512_mul_pd(dy, inv);
    const __m512d rel =
        _mm512_fmadd_pd(_mm512_sub_pd(vxb, vxa), tx, _mm512_mul_pd(_mm512_sub_pd(vyb, vya), ty));
    const __m512d f =
        _mm512_fmadd_pd(k, _mm512_sub_pd(len, _mm512_loadu_pd(rest + o)), _mm512_mul_pd(c, rel));
    const __m512d sx = _mm512_mul_pd(f, tx), sy = _mm512_mul_pd(f, ty);
    __m512d shx = _mm512_setzero_pd(), shy = _mm512_setzero_pd();
    if (chambers) {
      const __m512d dp = _mm512_sub_pd(lookup64(pressure, load_index(left + o)),
                                       lookup64(pressure, load_index(right + o)));
      shx = _mm512_mul_pd(dp, dy);
      shy = _mm512_sub_pd(shy, _mm512_mul_pd(dp, dx));
    }
    if (g < drag_groups) {
      // Quadratic drag on the mean velocity of the ends, split between them, and its Jacobian.
      const __m512d mx = _mm512_mul_pd(half, _mm512_add_pd(vxa, vxb));
      const __m512d my = _mm512_mul_pd(half, _mm512_add_pd(vya, vyb));
      const __m512d vt = _mm512_fmadd_pd(mx, tx, _mm512_mul_pd(my, ty));
      const __m512d vn = _mm512_fmsub_pd(my, tx, _mm512_mul_pd(mx, ty));
      const __m512d hl = _mm512_mul_pd(half, len);
      const __m512d gt = _mm512_mul_pd(_mm512_mul_pd(hl, _mm512_loadu_pd(drag_t + o)), abs(vt));
      const __m512d gn = _mm512_mul_pd(_mm512_mul_pd(hl, _mm512_loadu_pd(drag_n + o)), abs(vn));
      const __m512d ft = _mm512_mul_pd(gt, vt), fn = _mm512_mul_pd(gn, vn);
      shx = _mm512_sub_pd(shx, _mm512_fmsub_pd(ft, tx, _mm512_mul_pd(fn, ty)));
      shy = _mm512_sub_pd(shy, _mm512_fmadd_pd(ft, ty, _mm512_mul_pd(fn, tx)));
      const __m512d txx = _mm512_mul_pd(tx, tx), tyy = _mm512_mul_pd(ty, ty);
      _mm512_storeu_pd(gxx + o, _mm512_fmadd_pd(gt, txx, _mm512_mul_pd(gn, tyy)));
      _mm512_storeu_pd(gxy + o, _mm512_mul_pd(_mm512_sub_pd(gt, gn), _mm512_mul_pd(tx, ty)));
      _mm512_storeu_pd(gyy + o, _mm512_fmadd_pd(gt, tyy, _mm512_mul_pd(gn, txx)));
    }
    _mm512_storeu_pd(ax + o, _mm512_add_pd(shx, sx));
    _mm512_storeu_pd(ay + o, _mm512_add_pd(shy, sy));
    _mm512_storeu_pd(bx + o, _mm512_sub_pd(shx, sx));
    _mm512_storeu_pd(by + o, _mm512_sub_pd(shy, sy));
  }
}

namespace {

// Into the cells: every group's sixteen ends are different cells, so one permutation per cell
// register brings each its value. Quantity q of lane o is from_a[q][o] at end a and from_b[q][o]
// at end b; Q accumulators per register are independent, so the adds overlap.
template <int Q>
void gather(const std::int64_t* scatter_idx, const std::uint8_t* scatter_hit,
            const double* const (&from_a)[Q], const double* const (&from_b)[Q], int groups,
            Cells (&out)[Q]) {
  for (Cells& q : out)
    for (__m512d& r : q.r) r = _mm512_setzero_pd();
  for (int g = 0; g < groups; ++g) {
    const int o = g * kLanes;
    for (int r = 0; r < 4; ++r) {
      const __m512i idx = load_index(scatter_idx + (g * 4 + r) * kLanes);
      const __mmask8 hit = scatter_hit[g * 4 + r];
      for (int q = 0; q < Q; ++q) {
        const __m512d v = _mm512_permutex2var_pd(_mm512_loadu_pd(from_a[q] + o), idx,
                                                 _mm512_loadu_pd(from_b[q] + o));
        out[q].r[r] = _mm512_mask_add_pd(out[q].r[r], hit, out[q].r[r], v);
      }
    }
  }
}

}  // namespace

void SpringLanes::evaluate(const BodyState& s, ForceBuffer& total, DragJacobian* jac, double* oxx,
                           double* oxy, double* oyy) {
  lane_forces(s);
  const int n = num_cells_;
  Cells f[2];
  gather<2>(scatter_idx_.data(), scatter_hit_.data(), {ax_.data(), ay_.data()},
            {bx_.data(), by_.data()}, num_groups_, f);
  store_cells(f[0], total.fx.data(), n);
  store_cells(f[1], total.fy.data(), n);
  if (jac) {
    const double* const g[3] = {gxx_.data(), gxy_.data(), gyy_.data()};
    Cells j[3];
    gather<3>(scatter_idx_.data(), scatter_hit_.data(), g, g, num_drag_groups_, j);
    store_cells(j[0], jac->xx.data(), n);
    store_cells(j[1], jac->xy.data(), n);
    store_cells(j[2], jac->yy.data(), n);
  }
  for (std::size_t e = 0; e < outline_lane_.size(); ++e) {
    oxx[e] = gxx_[outline_lane_[e]];
    oxy[e] = gxy_[outline_lane_[e]];
    oyy[e] = gyy_[outline_lane_[e]];
  }
}

namespace {

// The implicit step's per-cell part in cell register r, as DragSolver::assemble computes it:
// a = I + hm D, its inverse i ([a b; b d]^-1 = [d -b; -b a] / (a d - b^2)), p = hm F, and the
// cell-block solution dv = i p.
struct CellSystem {
  __m512d axx, axy, ayy, ixx, ixy, iyy, px, py, dvx, dvy;
};

CellSystem cell_system(const Cells (&f)[2], const Cells (&j)[3], int r, __m512d hm) {
  const __m512d one = _mm512_set1_pd(1.0);
  CellSystem c;
  c.axx = _mm512_fmadd_pd(hm, j[0].r[r], one);
  c.axy = _mm512_mul_pd(hm, j[1].r[r]);
  c.ayy = _mm512_fmadd_pd(hm, j[2].r[r], one);
  const __m512d inv_det =
      _mm512_div_pd(one, _mm512_fmsub_pd(c.axx, c.ayy, _mm512_mul_pd(c.axy, c.axy)));
  c.ixx = _mm512_mul_pd(inv_det, c.ayy);
  c.ixy = _mm512_sub_pd(_mm512_setzero_pd(), _mm512_mul_pd(inv_det, c.axy));
  c.iyy = _mm512_mul_pd(inv_det, c.axx);
  c.px = _mm512_mul_pd(hm, f[0].r[r]);
  c.py = _mm512_mul_pd(hm, f[1].r[r]);
  c.dvx = _mm512_fmadd_pd(c.ixx, c.px, _mm512_mul_pd(c.ixy, c.py));
  c.dvy = _mm512_fmadd_pd(c.ixy, c.px, _mm512_mul_pd(c.iyy, c.py));
  return c;
}

}  // namespace

void SpringLanes::gather_forces(const BodyState& s, Cells (&f)[2], Cells (&j)[3]) {
  lane_forces(s);
  gather<2>(scatter_idx_.data(), scatter_hit_.data(), {ax_.data(), ay_.data()},
            {bx_.data(), by_.data()}, num_groups_, f);
  const double* const g[3] = {gxx_.data(), gxy_.data(), gyy_.data()};
  gather<3>(scatter_idx_.data(), scatter_hit_.data(), g, g, num_drag_groups_, j);
}

// v' = v + (I + hm D)^-1 hm F, x' = x + h v' per cell register, as DragSolver's cell blocks
// and NativeBackend's semi-implicit Euler do it.
void SpringLanes::step_cell_blocks(BodyState& s, double h, double hm) {
  Cells f[2], j[3];
  gather_forces(s, f, j);
  const int n = num_cells_;
  Cells x = load_cells(s.x.data(), n), y = load_cells(s.y.data(), n);
  Cells vx = load_cells(s.vx.data(), n), vy = load_cells(s.vy.data(), n);
  const __m512d vh = _mm512_set1_pd(h), vhm = _mm512_set1_pd(hm);
  for (int r = 0; r < 4; ++r) {
    const CellSystem c = cell_system(f, j, r, vhm);
    vx.r[r] = _mm512_add_pd(vx.r[r], c.dvx);
    vy.r[r] = _mm512_add_pd(vy.r[r], c.dvy);
    x.r[r] = _mm512_fmadd_pd(vh, vx.r[r], x.r[r]);
    y.r[r] = _mm512_fmadd_pd(vh, vy.r[r], y.r[r]);
  }
  store_cells(x, s.x.data(), n);
  store_cells(y, s.y.data(), n);
  store_cells(vx, s.vx.data(), n);
  store_cells(vy, s.vy.data(), n);
}

void SpringLanes::assemble(const BodyState& s, double hm, DragSolver& sys, Eigen::ArrayXd& dvx,
                           Eigen::ArrayXd& dvy) {
  Cells f[2], j[3];
  gather_forces(s, f, j);
  const __m512d vhm = _mm512_set1_pd(hm);
  CellSystem c[4];
  for (int r = 0; r < 4; ++r) c[r] = cell_system(f, j, r, vhm);
  auto store = [&](__m512d CellSystem::*field, Eigen::ArrayXd& to) {
    store_cells(Cells{{c[0].*field, c[1].*field, c[2].*field, c[3].*field}}, to.data(), num_cells_);
  };
  store(&CellSystem::axx, sys.axx);
  store(&CellSystem::axy, sys.axy);
  store(&CellSystem::ayy, sys.ayy);
  store(&CellSystem::ixx, sys.ixx);
  store(&CellSystem::ixy, sys.ixy);
  store(&CellSystem::iyy, sys.iyy);
  store(&CellSystem::px, sys.px);
  store(&CellSystem::py, sys.py);
  store(&CellSystem::dvx, dvx);
  store(&CellSystem::dvy, dvy);
  for (std::size_t e = 0; e < outline_lane_.size(); ++e) {
    sys.gxx[e] = hm * gxx_[outline_lane_[e]];
    sys.gxy[e] = hm * gxy_[outline_lane_[e]];
    sys.gyy[e] = hm * gyy_[outline_lane_[e]];
  }
}

}  // namespace animat

#endif  // __AVX512F__
