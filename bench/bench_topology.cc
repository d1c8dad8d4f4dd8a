// BM_GabrielGraph32 and BM_PlanarFaces32: the body topology of a typical adult, 32 cells in a
// compact jittered hexagonal patch, as recomputed every development step. The brute force is
// the reference the fast Gabriel graph must match. BM_PlanarFaces32's argument 0 walks only the
// outer face, as development does (skips.chambers_only_in_adult).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "base/rng.h"
#include "engine/topology/topology_faces.h"
#include "engine/topology/topology_gabriel.h"

namespace animat {
namespace {

constexpr int kCells = 32;
constexpr double kSpacing = 16.0;  // u, twice the cell radius: the springs' rest length
constexpr double kJitter = 2.0;    // u, uniform in [-kJitter, kJitter] on each axis

struct Body {
  std::vector<double> x, y;
};

// The kCells hexagonal lattice sites nearest the origin, jittered, in shuffled order (cells of
// a grown body are numbered by birth, not by place).
Body hex_patch(std::uint64_t seed) {
  std::vector<std::pair<double, double>> sites;
  for (int a = -6; a <= 6; ++a)
    for (int b = -6; b <= 6; ++b)
      sites.emplace_back(kSpacing * (a + 0.5 * b), kSpacing * (std::sqrt(3.0) / 2.0) * b);
  std::stable_sort(sites.begin(), sites.end(), [](const auto& p, const auto& q) {
    return std::hypot(p.first, p.second) < std::hypot(q.first, q.second);
  });
  sites.resize(kCells);
  Rng rng(seed);
  for (int i = kCells - 1; i > 0; --i) std::swap(sites[i], sites[rng.uniform_int(0, i)]);
  Body body;
  for (const auto& [sx, sy] : sites) {
    body.x.push_back(sx + rng.uniform(-kJitter, kJitter));
    body.y.push_back(sy + rng.uniform(-kJitter, kJitter));
  }
  return body;
}

void BM_GabrielGraph32(benchmark::State& state) {
  const Body body = hex_patch(11);
  std::vector<Edge> edges;
  gabriel_graph(body.x, body.y, edges);  // warm: later calls reuse the capacity
  for (auto _ : state) {
    gabriel_graph(body.x, body.y, edges);
    benchmark::DoNotOptimize(edges.data());
    benchmark::ClobberMemory();
  }
  state.counters["cells"] = kCells;
  state.counters["edges"] = static_cast<double>(edges.size());
}

void BM_GabrielGraphBruteForce32(benchmark::State& state) {
  const Body body = hex_patch(11);
  for (auto _ : state) benchmark::DoNotOptimize(gabriel_graph_brute_force(body.x, body.y));
}

void BM_PlanarFaces32(benchmark::State& state) {
  const Body body = hex_patch(11);
  std::vector<Edge> edges;
  gabriel_graph(body.x, body.y, edges);
  BodyFaces faces;
  const bool chambers = state.range(0) == 1;
  planar_faces(body.x, body.y, edges, faces, chambers);  // warm: later calls reuse the capacity
  for (auto _ : state) {
    planar_faces(body.x, body.y, edges, faces, chambers);
    benchmark::DoNotOptimize(faces.outline.data());
    benchmark::ClobberMemory();
  }
  state.counters["edges"] = static_cast<double>(edges.size());
  state.counters["chambers"] = faces.num_chambers();
  state.counters["outline"] = static_cast<double>(faces.outline.size());
}

BENCHMARK(BM_GabrielGraph32);
BENCHMARK(BM_GabrielGraphBruteForce32);
BENCHMARK(BM_PlanarFaces32)->Arg(1)->Arg(0);

}  // namespace
}  // namespace animat
