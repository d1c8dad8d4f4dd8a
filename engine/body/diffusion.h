// Diffusion of diffusive products along springs, conserving mass [paper]: per spring (i, j)
// and step, flux = D (c_j - c_i), added to i and subtracted from j. All fluxes are computed
// from the concentrations before the step (Jacobi), so the result does not depend on the
// order of the springs.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "engine/topology/topology_gabriel.h"

namespace animat {

// products: rows = products, one column per cell; rows lists the diffusive rows.
// flux: work buffer with at least as many entries as springs. No allocation.
template <typename Block>
void diffuse(Block&& products, std::span<const int> rows, std::span<const Edge> springs,
             double rate, std::span<typename std::decay_t<Block>::Scalar> flux) {
  using T = typename std::decay_t<Block>::Scalar;
  const T d = static_cast<T>(rate);
  const std::size_t ns = springs.size();
  for (int r : rows) {
    // The row through a pointer (Eigen's block indexing costs more than the additions).
    T* c = &products(r, 0);
    const std::ptrdiff_t step = products.colStride();
    for (std::size_t e = 0; e < ns; ++e)
      flux[e] = d * (c[springs[e].b * step] - c[springs[e].a * step]);
    for (std::size_t e = 0; e < ns; ++e) {
      c[springs[e].a * step] += flux[e];
      c[springs[e].b * step] -= flux[e];
    }
  }
}

}  // namespace animat
