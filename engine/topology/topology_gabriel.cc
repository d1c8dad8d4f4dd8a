// The fast Gabriel graph is a sieve, a row of pairs (i, j > i) at a time: the few cells near
// p_i rule out almost every non-edge at once, eight pairs to a vector; the survivors close to
// p_i are edges by a covering argument, any other survivor gets the direct scan over all cells.
// Every test, vector or scalar, evaluates the dot product of blocks() with the same operations
// in the same order, so the result is the brute force's, bit for bit.
#include "engine/topology/topology_gabriel.h"

#include <bit>
#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

#include "base/lane_dispatch.h"

namespace animat {
namespace {

// Whether cell k (at xk, yk) rules out the pair at (xi, yi), (xj, yj): the definition.
inline bool blocks(double xk, double yk, double xi, double yi, double xj, double yj) {
  const bool at_i = xk == xi && yk == yi;
  const bool at_j = xk == xj && yk == yj;
  return !at_i && !at_j && (xk - xi) * (xk - xj) + (yk - yi) * (yk - yj) <= 0.0;
}

// The sieve per instruction set (base/lane_dispatch.h), or once for the build's target.
#if ANIMAT_PER_TARGET
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v4")
namespace sieve_v4 {
#define ANIMAT_SIEVE_BLOCK 8
#include "engine/topology/topology_gabriel_sieve.inc"
#undef ANIMAT_SIEVE_BLOCK
}  // namespace sieve_v4
#pragma GCC pop_options
#pragma GCC push_options
#pragma GCC target("arch=x86-64-v3")
namespace sieve_v3 {
#define ANIMAT_SIEVE_BLOCK 4
#include "engine/topology/topology_gabriel_sieve.inc"
#undef ANIMAT_SIEVE_BLOCK
}  // namespace sieve_v3
#pragma GCC pop_options
#endif
namespace sieve_build {
#if defined(__AVX512F__)
#define ANIMAT_SIEVE_BLOCK 8
#elif defined(__AVX__)
#define ANIMAT_SIEVE_BLOCK 4
#else
#define ANIMAT_SIEVE_BLOCK 2
#endif
#include "engine/topology/topology_gabriel_sieve.inc"
#undef ANIMAT_SIEVE_BLOCK
}  // namespace sieve_build

}  // namespace

void gabriel_graph(std::span<const double> x, std::span<const double> y, std::vector<Edge>& out) {
#if ANIMAT_PER_TARGET
  static const auto best = [] {
    switch (lane_target()) {
      case LaneTarget::kV4:
        return &sieve_v4::gabriel_graph;
      case LaneTarget::kV3:
        return &sieve_v3::gabriel_graph;
      default:
        return &sieve_build::gabriel_graph;
    }
  }();
  best(x, y, out);
#else
  sieve_build::gabriel_graph(x, y, out);
#endif
}

std::vector<Edge> gabriel_graph_brute_force(std::span<const double> x, std::span<const double> y) {
  assert(x.size() == y.size());
  const std::size_t n = x.size();
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      bool empty = true;
      for (std::size_t k = 0; k < n; ++k)
        if (blocks(x[k], y[k], x[i], y[i], x[j], y[j])) empty = false;
      if (empty) edges.push_back({static_cast<int>(i), static_cast<int>(j)});
    }
  }
  return edges;
}

}  // namespace animat
