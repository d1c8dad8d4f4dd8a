// BM_PaperEvaluation: one full evaluation under experiments/paper_chemotaxis.yaml (development,
// test 1 and the four food tests) of the 32-cell genome experiments/genomes/embryo_1015.yaml
// (viable with (iii) over all of test 1; it grows a line), on the native backend, one thread;
// BM_PaperEvaluationChambered the same of genomes/embryo2d_2253.yaml (32 cells, 44 chambers:
// chamber pressure and normal drag at work). The argument switches
// one skip off: 0 none, 1 skips.prune_grn, 2 skips.stop_at_food, 3 skips.viability_early_out, 4
// skips.reuse_topology, 5 skips.chambers_only_in_adult, 6 skips.silent_inputs, 7
// skips.diffusive_products_only, 8 skips.actuation_precheck. 0 runs the food tests as the four
// lanes of one batch; 10 one after another (physics.batch_lanes = 1). 9 is 0.
#include <benchmark/benchmark.h>

#include "engine/evaluation/evaluator.h"
#include "genome/genome_file.h"
#include "physics_native/native_solver.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

void paper_evaluation(benchmark::State& state, const char* genome) {
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/paper_chemotaxis.yaml");
  // The reference genome's actuation fades before test 1 ends: with (iii) over all of test 1 it
  // stays viable, and the benchmark measures the whole evaluation.
  e.model.tests.actuation_window = 1.0;
  switch (state.range(0)) {
    case 1:
      e.model.skips.prune_grn = false;
      break;
    case 2:
      e.model.skips.stop_at_food = false;
      break;
    case 3:
      e.model.skips.viability_early_out = false;
      break;
    case 4:
      e.model.skips.reuse_topology = false;
      break;
    case 5:
      e.model.skips.chambers_only_in_adult = false;
      break;
    case 6:
      e.model.skips.silent_inputs = false;
      break;
    case 7:
      e.model.skips.diffusive_products_only = false;
      break;
    case 8:
      e.model.skips.actuation_precheck = false;
      break;
    case 10:
      e.model.physics.batch_lanes = 1;
      break;
  }
  const auto parts = first_party_components().parts(e);
  const Parts& used = *parts;
  const Genome g = read_genome_file(genome);
  long long steps = 0;
  double fitness = 0.0;
  for (auto _ : state) {
    const Evaluation ev = evaluate(g, e, used, 1);
    if (!ev.viable)
      state.SkipWithError(("the reference genome is not viable: " + ev.reason).c_str());
    steps = ev.simulated_steps;
    fitness = ev.fitness;
    benchmark::DoNotOptimize(ev.fitness);
  }
  state.counters["simulated_steps"] = static_cast<double>(steps);
  state.counters["fitness"] = fitness;
}

void BM_PaperEvaluation(benchmark::State& state) {
  paper_evaluation(state, ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml");
}
void BM_PaperEvaluationChambered(benchmark::State& state) {
  paper_evaluation(state, ANIMAT_SOURCE_DIR "/experiments/genomes/embryo2d_2253.yaml");
}

BENCHMARK(BM_PaperEvaluation)->DenseRange(0, 10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperEvaluationChambered)->DenseRange(0, 10)->Unit(benchmark::kMillisecond);

// BM_Development: the development alone (2,000 steps from the zygote to 32 cells) of the same
// genome on the backend of the second argument (0 native, 1 box2d). The first argument switches
// one skip off: 0 none, 1 skips.reuse_topology, 2 skips.chambers_only_in_adult,
// 3 skips.box2d_point_masses (Box2D only).
void BM_Development(benchmark::State& state) {
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/paper_chemotaxis.yaml");
  e.model.skips.reuse_topology = state.range(0) != 1;
  e.model.skips.chambers_only_in_adult = state.range(0) != 2;
  e.model.skips.box2d_point_masses = state.range(0) != 3;
  const Genome g = read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml");
  const Components& c = first_party_components();
  const char* backend = state.range(1) == 0 ? "native" : "box2d";
  int cells = 0;
  for (auto _ : state) {
    BodySimulation sim(e.model, c.backend(backend, e), c.controller("grn", e, g));
    sim.start_zygote();
    if (!sim.develop()) state.SkipWithError("the reference genome is unstable in development");
    cells = sim.num_cells();
  }
  state.counters["cells"] = cells;
}
BENCHMARK(BM_Development)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({3, 1})
    ->ArgNames({"skip_off", "box2d"})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace animat
