// BM_Box2dAdultStep: the step of BM_NativeAdultStep (reference 32-cell body, actuation, forces,
// one sub-step of h = 1/4) on the Box2D backend, at 1/1, 3/1 (default) and 8/3 velocity/position
// iterations; the third argument 0 gives the cells circle fixtures (skips.box2d_point_masses off).
#include <benchmark/benchmark.h>

#include "bench/bench_scenes.h"
#include "engine/body/body_topology.h"
#include "engine/model/force_laws.h"
#include "physics_box2d/box2d_backend.h"

namespace animat {
namespace {

void BM_Box2dAdultStep(benchmark::State& state) {
  PhysicsParams p;
  p.box2d.velocity_iterations = static_cast<int>(state.range(0));
  p.box2d.position_iterations = static_cast<int>(state.range(1));
  const bool point_masses = state.range(2) == 1;
  const BodyState body = reference_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  auto backend = make_box2d_backend(p, point_masses);
  backend->set_scene(scene, body);
  const auto table = activation_table(body.num_cells());
  int step = 0;
  for (auto _ : state) {
    backend->set_actuation(0, table[step++ % 60]);
    backend->substep(1.0 / p.substeps);
    benchmark::DoNotOptimize(backend->state(0).x.data());
  }
}

BENCHMARK(BM_Box2dAdultStep)
    ->Args({1, 1, 1})
    ->Args({3, 1, 1})
    ->Args({3, 0, 1})
    ->Args({8, 3, 1})
    ->Args({3, 1, 0});

}  // namespace
}  // namespace animat
