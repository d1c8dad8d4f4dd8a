// The GRN update's kernel (genome/grn_batch.h): plain loops over the cells of each row, compiled
// per instruction set and chosen at run time (base/lane_dispatch.h). Every cell's result comes
// from the same operations in the same order whatever the vector width, so every build and CPU
// gives the same bits.
#pragma once

namespace animat {

// Columns a row is padded to (one AVX-512 register of floats), whatever the build.
inline constexpr int kGrnColumns = 16;

template <typename T>
struct GrnStepPlan {
  int width = 0;   // columns computed, a multiple of kGrnColumns
  int stride = 0;  // elements from one row to the next, in the state and the activations
  int activations = 0, updated = 0, num_kept = 0, num_inputs = 0;
  // The weights by carrier: carrier k's nonzero entries are activation rows row[j] with values
  // value[j], j in [col_begin[k], col_begin[k + 1]).
  const int* col_begin = nullptr;
  const int* row = nullptr;
  const T* value = nullptr;
  // The carriers multiplied: state rows [0, end0) and [begin1, end1).
  int end0 = 0, begin1 = 0, end1 = 0;
  // Per updated row: its activation row, 1 - dt * decay, dt * c_max, c_max.
  const int* activation_of = nullptr;
  const T *keep = nullptr, *dt_c_max = nullptr, *c_max = nullptr;
};

// activation = tanh(W * state); then every updated row (products, then outputs)
// c <- clamp(keep c + dt c_max tanh(a), 0, c_max).
void grn_step(const GrnStepPlan<float>& plan, float* state, float* activation);
void grn_step(const GrnStepPlan<double>& plan, double* state, double* activation);

// tanh in float to about one ulp (1.4e-7 relative): an odd Taylor polynomial below 0.625,
// 1 - 2 / (exp(2|x|) + 1) above, |x| clamped at 10 (tanh(10) rounds to 1). Branch-free, so it
// vectorises; the same bits at every width.
float grn_tanh(float x);

}  // namespace animat
