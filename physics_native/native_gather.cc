#include "physics_native/native_gather.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace animat {
namespace {

void gather_scalar(int ns, const int* a, const int* b, const double* const src[],
                   double* const at_a[], double* const at_b[]) {
  for (int q = 0; q < kGatherQuantities; ++q)
    for (int e = 0; e < ns; ++e) {
      at_a[q][e] = src[q][a[e]];
      at_b[q][e] = src[q][b[e]];
    }
}

#if defined(__AVX512F__)
// The 32 entries of one cell quantity in four registers (cells past num_cells read as 0).
struct Table {
  __m512d r[4];
};

Table load_table(const double* p, int n) {
  Table t;
  for (int k = 0; k < 4; ++k) {
    const int left = n - 8 * k;
    const __mmask8 m = left >= 8 ? 0xFF : left <= 0 ? 0 : static_cast<__mmask8>((1u << left) - 1);
    t.r[k] = _mm512_maskz_loadu_pd(m, p + 8 * k);
  }
  return t;
}

// Entries idx (0..31) of the table: permutes pick within each pair of registers (index bits
// 0-3), bit 4 chooses the pair.
__m512d lookup(const Table& t, __m512i idx) {
  const __m512d lo = _mm512_permutex2var_pd(t.r[0], idx, t.r[1]);
  const __m512d hi = _mm512_permutex2var_pd(t.r[2], idx, t.r[3]);
  return _mm512_mask_blend_pd(_mm512_test_epi64_mask(idx, _mm512_set1_epi64(16)), lo, hi);
}
#endif

}  // namespace

void gather_ends(int num_springs, const int* a, const int* b, [[maybe_unused]] int num_cells,
                 const double* const src[kGatherQuantities], double* const at_a[kGatherQuantities],
                 double* const at_b[kGatherQuantities]) {
#if defined(__AVX512F__)
  if (num_cells <= 32) {
    Table tables[kGatherQuantities];
    for (int q = 0; q < kGatherQuantities; ++q) tables[q] = load_table(src[q], num_cells);
    for (int e = 0; e < num_springs; e += 8) {
      const __m512i ia =
          _mm512_cvtepi32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(a + e)));
      const __m512i ib =
          _mm512_cvtepi32_epi64(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(b + e)));
      for (int q = 0; q < kGatherQuantities; ++q) {
        _mm512_storeu_pd(at_a[q] + e, lookup(tables[q], ia));
        _mm512_storeu_pd(at_b[q] + e, lookup(tables[q], ib));
      }
    }
    return;
  }
#endif
  gather_scalar(num_springs, a, b, src, at_a, at_b);
}

}  // namespace animat
