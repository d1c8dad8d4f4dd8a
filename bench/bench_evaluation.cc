// BM_PaperEvaluation: one full evaluation under experiments/paper_chemotaxis.yaml (development,
// test 1 and the four food tests) of the viable 32-cell genome experiments/genomes/
// embryo_1015.yaml, on the native backend, one thread.
#include <benchmark/benchmark.h>

#include "engine/evaluator.h"
#include "genome/genome_file.h"
#include "plugins/builtin_components.h"

namespace animat {
namespace {

void BM_PaperEvaluation(benchmark::State& state) {
  const Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/paper_chemotaxis.yaml");
  const Genome g = read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml");
  long long steps = 0;
  double fitness = 0.0;
  for (auto _ : state) {
    const Evaluation ev = evaluate(g, e, builtin_components(), 1);
    if (!ev.viable)
      state.SkipWithError(("the reference genome is not viable: " + ev.reason).c_str());
    steps = ev.simulated_steps;
    fitness = ev.fitness;
    benchmark::DoNotOptimize(ev.fitness);
  }
  state.counters["simulated_steps"] = static_cast<double>(steps);
  state.counters["fitness"] = fitness;
}

BENCHMARK(BM_PaperEvaluation)->Arg(0)->Arg(1)->Arg(2)->Arg(3)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace animat
