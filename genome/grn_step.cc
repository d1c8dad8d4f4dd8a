#include "genome/grn_step.h"

#include <cmath>
#include <cstdint>
#include <cstring>

#include "base/lane_dispatch.h"

namespace animat {
namespace {

inline float tanh_lane(float x) {
  const float a0 = std::fabs(x);
  const float a = a0 < 10.0f ? a0 : 10.0f;
  // Below 0.625: tanh's Taylor series, odd terms to x^19 (its terms shrink by (2a/pi)^2).
  const float z = a * a;
  float p = float(6404582.0 / 10854718875.0);
  p = p * z + float(-929569.0 / 638512875.0);
  p = p * z + float(21844.0 / 6081075.0);
  p = p * z + float(-1382.0 / 155925.0);
  p = p * z + float(62.0 / 2835.0);
  p = p * z + float(-17.0 / 315.0);
  p = p * z + float(2.0 / 15.0);
  p = p * z + float(-1.0 / 3.0);
  p = p * z * a + a;
  // Above: exp(2a) = 2^n exp(r), r = 2a - n ln 2 (ln 2 in two parts) within +-0.35, exp(r) by
  // its Taylor polynomial to r^7.
  const float t = 2.0f * a;
  const std::int32_t ni = static_cast<std::int32_t>(t * 1.44269504f + 0.5f);  // >= 0: floor
  const float n = static_cast<float>(ni);
  const float r = (t - n * 0.693145751953125f) - n * 1.428606820309417e-06f;
  float e = float(1.0 / 5040);
  e = e * r + float(1.0 / 720);
  e = e * r + float(1.0 / 120);
  e = e * r + float(1.0 / 24);
  e = e * r + float(1.0 / 6);
  e = e * r + 0.5f;
  e = e * r + 1.0f;
  e = e * r + 1.0f;
  const std::int32_t bits = (ni + 127) << 23;
  float scale;
  std::memcpy(&scale, &bits, sizeof scale);
  const float big = 1.0f - 2.0f / (e * scale + 1.0f);
  // The branch chosen by its bits: GCC keeps a select between a division and another value as
  // control flow and then does not vectorise.
  std::int32_t small_bits, big_bits;
  std::memcpy(&small_bits, &p, sizeof p);
  std::memcpy(&big_bits, &big, sizeof big);
  const std::int32_t take_small = -static_cast<std::int32_t>(a < 0.625f);
  const std::int32_t y_bits = (small_bits & take_small) | (big_bits & ~take_small);
  float y;
  std::memcpy(&y, &y_bits, sizeof y);
  return std::copysign(y, x);
}

// Double precision is for studies of the float GRN's round-off: the library's tanh.
inline double tanh_lane(double x) {
  return std::tanh(x);
}

// The loops over the columns of one row take restrict pointer parameters, which GCC honours, so
// that they vectorise.
template <typename T>
inline void add_row(int w, T weight, const T* __restrict src, T* __restrict acc) {
#pragma omp simd
  for (int o = 0; o < w; ++o) acc[o] += src[o] * weight;
}

template <typename T>
inline void tanh_row(int w, T* __restrict a) {
#pragma omp simd
  for (int o = 0; o < w; ++o) a[o] = tanh_lane(a[o]);
}

template <typename T>
inline void update_row(int w, T keep, T dt_c_max, T c_max, const T* __restrict th,
                       T* __restrict c) {
#pragma omp simd
  for (int o = 0; o < w; ++o) {
    const T v = keep * c[o] + dt_c_max * th[o];
    const T low = v < T(0) ? T(0) : v;
    c[o] = low > c_max ? c_max : low;
  }
}

// Each activation sums its carriers' terms in carrier order; a zero weight (left out) would
// add +-0 to a sum that starts at +0, so leaving it out changes no bit.
template <typename T>
inline void step_rows(const GrnStepPlan<T>& p, T* state, T* activation) {
  const int w = p.width, s = p.stride;
  for (int a = 0; a < p.activations; ++a)
    for (int o = 0; o < w; ++o) activation[a * s + o] = T(0);
  const auto add = [&](int k) {
    for (int j = p.col_begin[k]; j < p.col_begin[k + 1]; ++j)
      add_row(w, p.value[j], state + k * s, activation + p.row[j] * s);
  };
  for (int k = 0; k < p.end0; ++k) add(k);
  for (int k = p.begin1; k < p.end1; ++k) add(k);
  for (int a = 0; a < p.activations; ++a) tanh_row(w, activation + a * s);
  for (int u = 0; u < p.updated; ++u) {
    const int r = u < p.num_kept ? u : u + p.num_inputs;
    update_row(w, p.keep[u], p.dt_c_max[u], p.c_max[u], activation + p.activation_of[u] * s,
               state + r * s);
  }
}

}  // namespace

void grn_step(const GrnStepPlan<float>& plan, float* state, float* activation) {
  run_lanes([&] { step_rows(plan, state, activation); });
}

void grn_step(const GrnStepPlan<double>& plan, double* state, double* activation) {
  step_rows(plan, state, activation);
}

float grn_tanh(float x) {
  return tanh_lane(x);
}

}  // namespace animat
