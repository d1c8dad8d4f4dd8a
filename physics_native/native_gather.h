// Gathers the values of both end cells of every spring into contiguous per-spring arrays, so
// the spring kernel reads no scattered memory. With AVX-512 and at most 32 cells the cell
// arrays sit in four vector registers each and every lookup is two in-register permutes and a
// blend: measured 4x faster than hardware gathers on this project's CPU (44 vs 192 ns for the
// four quantities of 72 springs). Otherwise a plain loop.
#pragma once

#include <cstddef>

namespace animat {

// Springs e < num_springs join cells a[e] and b[e] (< num_cells). The index arrays and outputs
// hold at least padded_springs(num_springs) entries; padding indices must be valid cells (0).
// src[q] is cell quantity q (x, y, vx, vy); at_a[q][e] / at_b[q][e] receive its end values.
inline constexpr int kGatherQuantities = 4;
constexpr int padded_springs(int num_springs) {
  return (num_springs + 7) / 8 * 8;
}

void gather_ends(int num_springs, const int* a, const int* b, int num_cells,
                 const double* const src[kGatherQuantities], double* const at_a[kGatherQuantities],
                 double* const at_b[kGatherQuantities]);

}  // namespace animat
