// Sums and means in a fixed order. Eigen's vectorised reductions associate the terms by the
// packet width the build's target sets (SSE2 and AVX round the mean of 16 of the body sizes
// 1-40 differently), so every sum that feeds the simulation, a score or a study goes through
// these: four running sums over the indices modulo 4, then (s0 + s1) + (s2 + s3), the same
// in every build (four chains of additions rather than one: a quarter of the latency).
#pragma once

#include <Eigen/Core>

namespace animat {

template <typename Derived>
double ordered_sum(const Eigen::ArrayBase<Derived>& v) {
  double s[4] = {0.0, 0.0, 0.0, 0.0};
  const Eigen::Index n = v.size();
  Eigen::Index i = 0;
  for (; i + 4 <= n; i += 4)
    for (int k = 0; k < 4; ++k) s[k] += v.coeff(i + k);
  for (int k = 0; i < n; ++i, ++k) s[k] += v.coeff(i);
  return (s[0] + s[1]) + (s[2] + s[3]);
}

template <typename Derived>
double ordered_mean(const Eigen::ArrayBase<Derived>& v) {
  return ordered_sum(v) / static_cast<double>(v.size());
}

}  // namespace animat
