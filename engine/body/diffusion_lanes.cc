#include "engine/body/diffusion_lanes.h"

#include <algorithm>
#include <cstdint>

#if defined(__AVX512F__)
#include <immintrin.h>

namespace animat {
namespace {

constexpr int kLanes = 16;

__mmask16 first(int n) {
  return n >= kLanes ? 0xFFFF : n <= 0 ? 0 : static_cast<__mmask16>((1u << n) - 1);
}

}  // namespace

void DiffusionLanes::prepare(std::span<const Edge> springs) {
  springs_.assign(springs.begin(), springs.end());
  a_.assign(kMaxSprings, 0);
  b_.assign(kMaxSprings, 0);
  // Each cell's springs in spring order, with the sign of its share of the flux.
  std::vector<std::vector<std::pair<int, bool>>> at(kMaxCells);
  for (std::size_t e = 0; e < springs.size(); ++e) {
    a_[e] = springs[e].a;
    b_[e] = springs[e].b;
    at[springs[e].a].push_back({static_cast<int>(e), true});
    at[springs[e].b].push_back({static_cast<int>(e), false});
  }
  steps_ = 0;
  for (const auto& list : at) steps_ = std::max(steps_, static_cast<int>(list.size()));
  lane_.assign(static_cast<std::size_t>(2 * steps_) * kLanes, 0);
  for (auto* v : {&plus_, &minus_, &bit5_, &bit6_}) v->assign(2 * steps_, 0);
  for (int c = 0; c < kMaxCells; ++c)
    for (int k = 0; k < static_cast<int>(at[c].size()); ++k) {
      const auto [lane, plus] = at[c][k];
      const int t = (c / kLanes) * steps_ + k;
      const auto bit = static_cast<std::uint16_t>(1u << (c % kLanes));
      lane_[t * kLanes + c % kLanes] = lane;
      (plus ? plus_ : minus_)[t] |= bit;
      if (lane & 32) bit5_[t] |= bit;
      if (lane & 64) bit6_[t] |= bit;
    }
}

// R rows at once: the same tables for every row, loaded once per step for all of them, and R
// independent chains of additions in flight; each row gets exactly the one-row operations.
template <int R>
void DiffusionLanes::diffuse_rows(float* const (&rows)[R], int num_cells, float rate) const {
  const __mmask16 mask[2] = {first(num_cells), first(num_cells - kLanes)};
  const int registers = num_cells > kLanes ? 2 : 1;
  const __m512 d = _mm512_set1_ps(rate);
  __m512 old[R][2];
  for (int i = 0; i < R; ++i) {
    old[i][0] = _mm512_maskz_loadu_ps(mask[0], rows[i]);
    old[i][1] = _mm512_maskz_loadu_ps(mask[1], rows[i] + kLanes);
  }
  // flux[e] = D (c_b - c_a), sixteen springs per register.
  __m512 flux[R][kMaxSprings / kLanes];
  for (int g = 0; g < kMaxSprings / kLanes; ++g) {
    const __m512i ia = _mm512_loadu_si512(a_.data() + g * kLanes);
    const __m512i ib = _mm512_loadu_si512(b_.data() + g * kLanes);
    for (int i = 0; i < R; ++i)
      flux[i][g] =
          _mm512_mul_ps(d, _mm512_sub_ps(_mm512_permutex2var_ps(old[i][0], ib, old[i][1]),
                                         _mm512_permutex2var_ps(old[i][0], ia, old[i][1])));
  }
  for (int reg = 0; reg < registers; ++reg) {
    __m512 c[R];
    for (int i = 0; i < R; ++i) c[i] = old[i][reg];
    for (int k = 0; k < steps_; ++k) {
      const int t = reg * steps_ + k;
      const __m512i lane = _mm512_loadu_si512(lane_.data() + t * kLanes);
      const __mmask16 b5 = bit5_[t], b6 = bit6_[t], plus = plus_[t], minus = minus_[t];
      for (int i = 0; i < R; ++i) {
        const __m512* fl = flux[i];
        const __m512 low = _mm512_mask_blend_ps(b5, _mm512_permutex2var_ps(fl[0], lane, fl[1]),
                                                _mm512_permutex2var_ps(fl[2], lane, fl[3]));
        const __m512 f = _mm512_mask_blend_ps(b6, low, _mm512_permutex2var_ps(fl[4], lane, fl[5]));
        c[i] = _mm512_mask_add_ps(c[i], plus, c[i], f);
        c[i] = _mm512_mask_sub_ps(c[i], minus, c[i], f);
      }
    }
    for (int i = 0; i < R; ++i) _mm512_mask_storeu_ps(rows[i] + reg * kLanes, mask[reg], c[i]);
  }
}

void DiffusionLanes::diffuse(float* data, std::ptrdiff_t stride, std::span<const int> rows,
                             int num_cells, std::span<const Edge> springs, float rate) {
  if (springs.empty()) return;  // nothing flows (and no tables were made)
  if (!std::equal(springs.begin(), springs.end(), springs_.begin(), springs_.end()))
    prepare(springs);
  std::size_t i = 0;
  for (; i + 2 <= rows.size(); i += 2) {
    float* const two[2] = {data + rows[i] * stride, data + rows[i + 1] * stride};
    diffuse_rows<2>(two, num_cells, rate);
  }
  if (i < rows.size()) {
    float* const one[1] = {data + rows[i] * stride};
    diffuse_rows<1>(one, num_cells, rate);
  }
}

}  // namespace animat
#endif  // __AVX512F__
