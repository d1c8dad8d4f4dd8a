// Evolution: checkpoints round-trip exactly, the same population for any thread count, a run
// killed at any moment resumes to the uninterrupted result, and fitness follows Eq. 1.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <filesystem>

#include "engine/embedded_experiments.h"
#include "engine/evolution_checkpoint.h"
#include "engine/evolution_run.h"
#include "genome/atomic_file.h"
#include "genome/input_error.h"
#include "plugins/builtin_components.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

const Components& make = builtin_components();

// The quick experiment made smaller still: a few generations in well under a second.
Experiment tiny() {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.ga.population = 8;
  e.ga.elitism = 1;
  e.ga.max_generations = 4;
  e.model.development.steps = 300;
  e.model.tests.locomotion_steps = 300;
  e.model.tests.food_steps = 300;
  e.model.fitness.t_max = 300;
  e.output.checkpoint_every = 1;
  return e;
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() /
                     ("animat_evolution_test_" + std::to_string(::getpid()) + "_" + name);
  fs::remove_all(d);
  return d;
}

TEST(Evolution, FitnessIsEquationOne) {
  Evaluation ev;
  ev.displacement = 40.0;
  ev.remaining = {0.0, 100.0, 400.0, 0.0};
  ev.food_steps = {7500, 15000, 15000, 0};
  const FitnessParams f;  // c_m 80, c_f 400, t_max 15000, s_r 4
  const double expected = 40.0 / 80.0 + (1 + 4 * 0.5) + (1 - 0.25) + 0.0 + (1 + 4);
  EXPECT_DOUBLE_EQ(chemotaxis_fitness(ev, f, 4), expected);
  EXPECT_DOUBLE_EQ(chemotaxis_fitness(ev, f, 0), 0.5);
}

// ga.placements: generation: every individual of a generation is measured on the same food
// placements, elites included (re-evaluated), and the champion is that generation's best.
TEST(Evolution, SharedPlacementsMeasureEveryIndividualOnTheGenerationsFood) {
  Experiment e = tiny();
  e.ga.placements = FoodPlacements::kGeneration;
  e.ga.elitism = 2;
  const Evolution evo(e, make);
  EvolutionState s;
  evo.start(s);
  for (int g = 1; g <= 2; ++g) {
    const EvolutionState before = s;
    evo.next(s);
    const std::uint64_t seed = s.population[0].eval_seed;
    for (const Individual& ind : s.population) EXPECT_EQ(ind.eval_seed, seed) << g;
    EXPECT_NE(seed, before.population[0].eval_seed) << "new placements every generation";
    const std::vector<int> order = Evolution::ranking(before.population);
    for (int i = 0; i < e.ga.elitism; ++i) {
      EXPECT_EQ(s.population[i].genome, before.population[order[i]].genome);
      const Evaluation again = evaluate(s.population[i].genome, e, make, seed);
      EXPECT_EQ(s.population[i].eval.fitness, again.fitness) << "elite " << i << " re-evaluated";
    }
    EXPECT_EQ(s.champion.eval.fitness,
              s.population[Evolution::ranking(s.population)[0]].eval.fitness);
  }
}

// ga.placements: individual: each offspring draws its own placements; elites keep theirs.
TEST(Evolution, OwnPlacementsKeepTheElitesEvaluation) {
  Experiment e = tiny();
  e.ga.placements = FoodPlacements::kIndividual;
  e.ga.elitism = 2;
  const Evolution evo(e, make);
  EvolutionState s;
  evo.start(s);
  const EvolutionState before = s;
  evo.next(s);
  const std::vector<int> order = Evolution::ranking(before.population);
  for (int i = 0; i < e.ga.elitism; ++i) {
    EXPECT_EQ(s.population[i].eval_seed, before.population[order[i]].eval_seed);
    EXPECT_EQ(s.population[i].eval.fitness, before.population[order[i]].eval.fitness);
  }
  EXPECT_NE(s.population[e.ga.elitism].eval_seed, s.population[e.ga.elitism + 1].eval_seed);
}

TEST(Evolution, CheckpointRoundTripsExactly) {
  const Experiment e = tiny();
  const Evolution evo(e, make);
  EvolutionState s;
  evo.start(s);
  evo.next(s);
  s.population[0].eval.reason = "a \"quoted\" reason: with \\ and :";
  const Checkpoint c{"0123456789abcdef", s, "generation,best\n0,1\n"};
  const Checkpoint back = parse_checkpoint(checkpoint_to_yaml(c), "checkpoint");
  EXPECT_EQ(back.experiment_hash, c.experiment_hash);
  EXPECT_EQ(back.generations_csv, c.generations_csv);
  EXPECT_EQ(back.state.generation, s.generation);
  EXPECT_EQ(back.state.champion_generation, s.champion_generation);
  EXPECT_EQ(back.state.population[0].eval.reason, s.population[0].eval.reason);
  EXPECT_EQ(population_hash(back.state.population), population_hash(s.population));
  EXPECT_EQ(back.state.champion.genome, s.champion.genome);
  EXPECT_EQ(checkpoint_to_yaml(back), checkpoint_to_yaml(c));
}

TEST(Evolution, SamePopulationForOneAndTwoThreads) {
  const Experiment e = tiny();
  std::uint64_t hash[2];
  for (int t = 1; t <= 2; ++t) {
    omp_set_num_threads(t);
    const Evolution evo(e, make);
    EvolutionState s;
    evo.start(s);
    while (!s.finished) evo.next(s);
    hash[t - 1] = population_hash(s.population);
    EXPECT_GE(s.champion.eval.cells, e.model.tests.min_cells);
  }
  EXPECT_EQ(hash[0], hash[1]);
}

// A run stopped after any generation and resumed from its checkpoint ends where the
// uninterrupted run ends (killing a real process at random moments: cli_test.cc).
TEST(Evolution, ResumeFromACheckpointMatchesTheUninterruptedRun) {
  const Experiment e = tiny();
  const fs::path whole = temp_dir("whole");
  const EvolutionState ref = run_evolution(e, {whole, false, {}}, make);
  ASSERT_TRUE(ref.finished);
  for (int stop_after = 0; stop_after < e.ga.max_generations; ++stop_after) {
    const fs::path dir = temp_dir("stopped" + std::to_string(stop_after));
    // Stop the run by throwing from the progress callback after `stop_after` generations.
    struct Stop {};
    RunOptions o{dir, false, [&](const GenerationStats& g, const EvolutionState&) {
                   if (g.generation == stop_after) throw Stop{};
                 }};
    EXPECT_THROW(run_evolution(e, o, make), Stop);
    const EvolutionState s = resume_evolution({dir, false, {}}, make);
    EXPECT_NE(read_file(dir / "evolve.log").find("resumed at generation"), std::string::npos);
    EXPECT_EQ(population_hash(s.population), population_hash(ref.population)) << stop_after;
    EXPECT_EQ(read_file(dir / "champion.yaml"), read_file(whole / "champion.yaml"));
    fs::remove_all(dir);
  }
  // A finished run resumes to itself without running anything.
  const EvolutionState again = resume_evolution({whole, false, {}}, make);
  EXPECT_TRUE(again.finished);
  EXPECT_EQ(population_hash(again.population), population_hash(ref.population));
  fs::remove_all(whole);
}

TEST(Evolution, ExistingRunDirectoryIsNotOverwritten) {
  const fs::path dir = temp_dir("existing");
  fs::create_directories(dir);
  write_file_atomic(dir / "keep.txt", "x");
  EXPECT_THROW(run_evolution(tiny(), {dir, false, {}}, make), InputError);
  EXPECT_TRUE(fs::exists(dir / "keep.txt"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace animat
