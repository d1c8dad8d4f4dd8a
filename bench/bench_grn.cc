// BM_GrnStep: one GRN step for the 32 cells of a body, on the shipped 40-element reference
// genome. Variants show what precision, pruning and the inputs that are 0 in test 1 cost.
#include <benchmark/benchmark.h>

#include "base/rng.h"
#include "genome/genome_file.h"
#include "genome/grn_batch.h"

namespace animat {
namespace {

constexpr int kCells = 32;

const Genome& reference_genome() {
  static const Genome g =
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/reference_40.yaml");
  return g;
}

template <typename T>
void grn_step(benchmark::State& state, bool prune, bool adult = false, bool skip_silent = false) {
  const Network net = decode(reference_genome(), GrnParams{}, prune);
  GrnBatch<T> grn(net, kCells);
  grn.set_num_cells(kCells);
  Rng rng(7);
  for (int j = 0; j < kCells; ++j) {
    for (int k = 0; k < 3; ++k) grn.input(k, j) = static_cast<T>(rng.uniform());
    grn.input(static_cast<int>(InputRole::kBias), j) = 1;
  }
  for (int s = 0; s < 200; ++s) grn.step();  // leave the all-zero start behind
  if (adult) {                               // test 1: the morphogens and the food are 0
    for (int j = 0; j < kCells; ++j)
      for (int k = 0; k < 3; ++k) grn.input(k, j) = 0;
    if (skip_silent) grn.set_silent_inputs(0b10111u);
  }
  for (auto _ : state) {
    grn.step();
    benchmark::ClobberMemory();
  }
  state.counters["rows"] = grn.num_kept() + kNumOutputs;
  state.counters["cells"] = kCells;
}

void BM_GrnStep(benchmark::State& s) {
  grn_step<float>(s, true);
}
// Test 1's inputs; the argument is skips.silent_inputs.
void BM_GrnStepAdult(benchmark::State& s) {
  grn_step<float>(s, true, true, s.range(0) != 0);
}
void BM_GrnStepDouble(benchmark::State& s) {
  grn_step<double>(s, true);
}
void BM_GrnStepUnpruned(benchmark::State& s) {
  grn_step<float>(s, false);
}
void BM_GrnStepDoubleUnpruned(benchmark::State& s) {
  grn_step<double>(s, false);
}

BENCHMARK(BM_GrnStep);
BENCHMARK(BM_GrnStepAdult)->Arg(0)->Arg(1);
BENCHMARK(BM_GrnStepDouble);
BENCHMARK(BM_GrnStepUnpruned);
BENCHMARK(BM_GrnStepDoubleUnpruned);

}  // namespace
}  // namespace animat
