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
  for (int r : rows) {
    for (std::size_t e = 0; e < springs.size(); ++e)
      flux[e] = d * (products(r, springs[e].b) - products(r, springs[e].a));
    for (std::size_t e = 0; e < springs.size(); ++e) {
      products(r, springs[e].a) += flux[e];
      products(r, springs[e].b) -= flux[e];
    }
  }
}

}  // namespace animat
