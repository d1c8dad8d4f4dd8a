#include "engine/diffusion_lanes.h"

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

void DiffusionLanes::diffuse(float* data, std::ptrdiff_t stride, std::span<const int> rows,
                             int num_cells, std::span<const Edge> springs, float rate) {
  if (springs.empty()) return;  // nothing flows (and no tables were made)
  if (!std::equal(springs.begin(), springs.end(), springs_.begin(), springs_.end()))
    prepare(springs);
  const __mmask16 mask[2] = {first(num_cells), first(num_cells - kLanes)};
  const int registers = num_cells > kLanes ? 2 : 1;
  const __m512 d = _mm512_set1_ps(rate);
  for (const int r : rows) {
    float* row = data + r * stride;
    const __m512 old0 = _mm512_maskz_loadu_ps(mask[0], row);
    const __m512 old1 = _mm512_maskz_loadu_ps(mask[1], row + kLanes);
    // flux[e] = D (c_b - c_a), sixteen springs per register.
    __m512 flux[kMaxSprings / kLanes];
    for (int g = 0; g < kMaxSprings / kLanes; ++g) {
      const __m512i ia = _mm512_loadu_si512(a_.data() + g * kLanes);
      const __m512i ib = _mm512_loadu_si512(b_.data() + g * kLanes);
      flux[g] = _mm512_mul_ps(d, _mm512_sub_ps(_mm512_permutex2var_ps(old0, ib, old1),
                                               _mm512_permutex2var_ps(old0, ia, old1)));
    }
    for (int reg = 0; reg < registers; ++reg) {
      __m512 c = reg == 0 ? old0 : old1;
      for (int k = 0; k < steps_; ++k) {
        const int t = reg * steps_ + k;
        const __m512i lane = _mm512_loadu_si512(lane_.data() + t * kLanes);
        const __m512 low =
            _mm512_mask_blend_ps(bit5_[t], _mm512_permutex2var_ps(flux[0], lane, flux[1]),
                                 _mm512_permutex2var_ps(flux[2], lane, flux[3]));
        const __m512 f =
            _mm512_mask_blend_ps(bit6_[t], low, _mm512_permutex2var_ps(flux[4], lane, flux[5]));
        c = _mm512_mask_add_ps(c, plus_[t], c, f);
        c = _mm512_mask_sub_ps(c, minus_[t], c, f);
      }
      _mm512_mask_storeu_ps(row + reg * kLanes, mask[reg], c);
    }
  }
}

}  // namespace animat
#endif  // __AVX512F__
