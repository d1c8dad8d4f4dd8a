// Evolution: checkpoints round-trip exactly, the same population for any thread count, a run
// killed at any moment or stopped by a dealer giving a generation up resumes to the
// uninterrupted result, and fitness follows Eq. 1.
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <functional>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/config/embedded_experiments.h"
#include "engine/evaluation/fitness.h"
#include "engine/evolution/evolution_checkpoint.h"
#include "engine/evolution/evolution_run.h"
#include "engine/evolution/evolution_wire.h"
#include "engine/evolution/hall_of_fame.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

const Components& make = first_party_components();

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

RunOptions in(const fs::path& dir,
              std::function<void(const GenerationStats&, const EvolutionState&)> on = {}) {
  RunOptions o;
  o.dir = dir;
  o.on_generation = std::move(on);
  return o;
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

// fitness.cap_locomotion: d / c_m counts at most 1 + s_r (one food test reached at once) in
// the chemotaxis task; below the cap, and in the locomotion task, it is Eq. 1's term.
TEST(Evolution, TheCappedLocomotionTermCannotOutscoreAReachedTest) {
  Evaluation ev;
  ev.displacement = 2000.0;
  ev.remaining = {400.0, 400.0, 400.0, 400.0};
  ev.food_steps = {15000, 15000, 15000, 15000};
  FitnessParams f;
  f.cap_locomotion = true;
  EXPECT_DOUBLE_EQ(chemotaxis_fitness(ev, f, 4), 1.0 + f.s_r);
  EXPECT_DOUBLE_EQ(locomotion_term(ev.displacement, f, 4), 1.0 + f.s_r);
  EXPECT_DOUBLE_EQ(chemotaxis_fitness(ev, f, 0), 2000.0 / 80.0);
  ev.displacement = 40.0;
  EXPECT_DOUBLE_EQ(chemotaxis_fitness(ev, f, 4), 0.5);
  f.cap_locomotion = false;
  ev.displacement = 2000.0;
  EXPECT_DOUBLE_EQ(chemotaxis_fitness(ev, f, 4), 2000.0 / 80.0);
}

// Viability (iv): from ga.no_lines_from on, no viable individual is a line; before it lines are
// viable and the run is the run without the key, to the bit; from ga.chambers_from on, every
// viable individual has a chamber.
TEST(Evolution, LinesAreNotViableFromTheirGeneration) {
  Experiment e = tiny();
  e.ga.population = 12;
  const auto lines = [](const EvolutionState& s) {
    int n = 0;
    for (const Individual& ind : s.population) n += ind.eval.viable && ind.eval.line;
    return n;
  };
  // A run whose population holds lines at generation 1.
  EvolutionState a;
  for (e.seed = 1; e.seed <= 20; ++e.seed) {
    const Evolution plain(e, make);
    plain.start(a);
    plain.next(a);
    if (lines(a) > 0) break;
  }
  ASSERT_GT(lines(a), 0) << "no run of seeds 1-20 holds a line";
  e.ga.no_lines_from = 2;
  const Evolution later(e, make);
  EvolutionState b;
  later.start(b);
  later.next(b);
  EXPECT_EQ(population_hash(b.population), population_hash(a.population));
  later.next(b);  // generation 2
  EXPECT_EQ(lines(b), 0);
  // From the start: the seed genome itself is no line.
  e.ga.no_lines_from = 0;
  const Evolution never(e, make);
  EvolutionState c;
  never.start(c);
  EXPECT_EQ(lines(c), 0);
  // ga.chambers_from: no viable body without a chamber, chains too.
  e.ga.no_lines_from = -1;
  e.ga.chambers_from = 0;
  const Evolution chambered(e, make);
  EvolutionState d;
  chambered.start(d);
  chambered.next(d);
  for (const Individual& ind : d.population)
    EXPECT_TRUE(!ind.eval.viable || ind.eval.chambers > 0) << ind.eval.reason;
}

// A generation in which no individual is viable ends the run, and the champion stays the one
// before: two-cell bodies never have a chamber, so under ga.chambers_from: 1 every offspring of
// generation 1 fails (iv).
TEST(Evolution, ARunEndsWhenItsPopulationDiesOut) {
  Experiment e = tiny();
  e.model.development.max_cells = 2;
  e.model.tests.min_cells = 2;
  e.ga.chambers_from = 1;
  const Evolution evo(e, make);
  EvolutionState s;
  evo.start(s);
  EXPECT_FALSE(s.finished);
  const Individual champion = s.champion;
  ASSERT_TRUE(champion.eval.viable);
  evo.next(s);
  for (const Individual& ind : s.population) EXPECT_FALSE(ind.eval.viable);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(s.generation, 1);
  EXPECT_NE(s.stop_reason.find("died out"), std::string::npos) << s.stop_reason;
  // The champion stays the last viable generation's best.
  EXPECT_EQ(s.champion.genome, champion.genome);
  EXPECT_EQ(s.champion_generation, 0);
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

// The state of the tiny experiment after generation 1.
EvolutionState after_generation_one() {
  const Evolution evo(tiny(), make);
  EvolutionState s;
  evo.start(s);
  evo.next(s);
  return s;
}

TEST(Evolution, CheckpointRoundTripsExactly) {
  EvolutionState s = after_generation_one();
  s.population[0].eval.reason = "a \"quoted\" reason: with \\ and :";
  const Checkpoint c{"0123456789abcdef", s, "generation,best\n0,1\n",
                     std::vector<FameEntry>{{1, 2.5, 7, s.champion.genome}}};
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

// A dealer that runs the tasks last first, each through the bytes another process would get and
// send back: what a multi-process dealer does, in one process.
class ReversedWireDealer final : public TaskDealer {
 public:
  std::vector<TaskResult> run(const Evolution& evo, const TaskBatch& batch) const override {
    const TaskBatch sent = decode_batch(encode_batch(batch));
    std::vector<TaskResult> out(batch.count);
    for (int k = batch.count - 1; k >= 0; --k)
      out[k] = decode_results(encode_results({evo.run_task(sent, k)}))[0];
    return out;
  }
};

TEST(Evolution, TasksInAnyOrderThroughTheirBytesGiveTheSameRun) {
  const Experiment e = tiny();
  std::uint64_t hash[2];
  EvolutionState end[2];
  const ReversedWireDealer reversed;
  for (int way = 0; way < 2; ++way) {
    Evolution evo(e, make);
    if (way == 1) evo.set_dealer(reversed);
    EvolutionState& s = end[way];
    evo.start(s);
    while (!s.finished) evo.next(s);
    hash[way] = population_hash(s.population);
  }
  EXPECT_EQ(hash[0], hash[1]);
  ASSERT_EQ(end[0].population.size(), end[1].population.size());
  for (std::size_t i = 0; i < end[0].population.size(); ++i) {
    const Individual &a = end[0].population[i], &b = end[1].population[i];
    EXPECT_EQ(a.genome, b.genome);
    EXPECT_EQ(a.eval_seed, b.eval_seed);
    EXPECT_EQ(a.eval.fitness, b.eval.fitness);
    EXPECT_EQ(a.eval.reason, b.eval.reason);
    EXPECT_EQ(a.eval.remaining, b.eval.remaining);
    EXPECT_EQ(a.eval.simulated_steps, b.eval.simulated_steps);
  }
}

// A run stopped after any generation and resumed from its checkpoint ends where the
// uninterrupted run ends (killing a real process at random moments: cli_test.cc).
TEST(Evolution, ResumeFromACheckpointMatchesTheUninterruptedRun) {
  const Experiment e = tiny();
  const fs::path whole = temp_dir("whole");
  const EvolutionState ref = run_evolution(e, in(whole), make);
  ASSERT_TRUE(ref.finished);
  for (int stop_after = 0; stop_after < e.ga.max_generations; ++stop_after) {
    const fs::path dir = temp_dir("stopped" + std::to_string(stop_after));
    // Stop the run by throwing from the progress callback after `stop_after` generations.
    struct Stop {};
    const RunOptions o = in(dir, [&](const GenerationStats& g, const EvolutionState&) {
      if (g.generation == stop_after) throw Stop{};
    });
    EXPECT_THROW(run_evolution(e, o, make), Stop);
    const EvolutionState s = resume_evolution(read_run_experiment(dir), in(dir), make);
    EXPECT_NE(read_file(dir / "evolve.log").find("resumed at generation"), std::string::npos);
    EXPECT_EQ(population_hash(s.population), population_hash(ref.population)) << stop_after;
    EXPECT_EQ(read_file(dir / "champion.yaml"), read_file(whole / "champion.yaml"));
    for (const char* kept : {"champions.yaml", "hall_of_fame.yaml"})
      EXPECT_EQ(read_file(dir / kept), read_file(whole / kept)) << kept << " " << stop_after;
    fs::remove_all(dir);
  }
  // A finished run resumes to itself without running anything.
  const EvolutionState again = resume_evolution(read_run_experiment(whole), in(whole), make);
  EXPECT_TRUE(again.finished);
  EXPECT_EQ(population_hash(again.population), population_hash(ref.population));
  fs::remove_all(whole);
}

// generations.csv: the spread of each generation and the best so far, which a resume carries on.
TEST(Evolution, GenerationsCsvHasTheSpreadAndTheBestSoFar) {
  const Experiment e = tiny();
  const fs::path dir = temp_dir("spread");
  std::vector<GenerationStats> seen;
  const EvolutionState s = run_evolution(
      e, in(dir, [&](const GenerationStats& g, const EvolutionState&) { seen.push_back(g); }),
      make);
  ASSERT_EQ(seen.size(), std::size_t(e.ga.max_generations) + 1);
  double so_far = -1e300;
  for (const GenerationStats& g : seen) {
    EXPECT_LE(g.min, g.median);
    EXPECT_LE(g.median, g.best);
    EXPECT_GE(g.stddev, 0.0);
    so_far = std::max(so_far, g.best);
    EXPECT_EQ(g.best_so_far, so_far);
  }
  EXPECT_EQ(read_file(dir / "generations.csv").rfind(generations_csv_header(), 0), 0u);
  // An older run's file: the new columns empty, best_so_far computed.
  const std::string old =
      "generation,best_fitness,mean_fitness,median_fitness,viable_fraction,mean_genome_size,"
      "mean_cells,evaluations,seconds,evaluations_per_second\n"
      "0,2,1,1,1,40,12,10,0.100,100.000\n1,1.5,1,1,1,40,12,10,0.100,100.000\n";
  EXPECT_EQ(upgraded_generations_csv(old), generations_csv_header() +
                                               "0,2,1,1,,,2,1,40,12,10,0.100,100.000\n" +
                                               "1,1.5,1,1,,,2,1,40,12,10,0.100,100.000\n");
  EXPECT_EQ(upgraded_generations_csv(generations_csv_header()), generations_csv_header());
  EXPECT_TRUE(s.finished);
  fs::remove_all(dir);
}

// Each generation's best is kept; the hall of fame holds the ten best of them, distinct, each
// scored on the held-out placements, each read back exactly; best.yaml is its first.
TEST(Evolution, TheHallOfFameKeepsTheTenBestOfTheGenerationsBestsOnHeldOutPlacements) {
  Experiment e = tiny();
  e.ga.max_generations = 6;
  const fs::path dir = temp_dir("fame");
  std::vector<double> best;
  run_evolution(
      e, in(dir, [&](const GenerationStats& g, const EvolutionState&) { best.push_back(g.best); }),
      make);
  const std::vector<FameEntry> each =
      parse_fame_entries(read_file(dir / "champions.yaml"), "champions.yaml");
  ASSERT_EQ(each.size(), best.size());
  for (std::size_t g = 0; g < each.size(); ++g) {
    EXPECT_EQ(each[g].generation, static_cast<int>(g));
    EXPECT_EQ(each[g].fitness, best[g]);
  }
  const std::vector<FameEntry> hall =
      parse_fame_entries(read_file(dir / "hall_of_fame.yaml"), "hall_of_fame.yaml");
  ASSERT_FALSE(hall.empty());
  EXPECT_LE(hall.size(), std::size_t(kHallOfFameSize));
  const Evolution evo(with_absolute_paths(e), make);
  for (std::size_t k = 0; k < hall.size(); ++k) {
    EXPECT_EQ(hall[k].eval_seed, evo.held_out_seed());
    EXPECT_EQ(evo.evaluate_held_out(hall[k].genome).fitness, hall[k].fitness);
    // Each one a generation's best.
    EXPECT_EQ(each[hall[k].generation].genome, hall[k].genome);
    if (k > 0) {
      EXPECT_GE(hall[k - 1].fitness, hall[k].fitness);
    }
    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(hall[j].genome, hall[k].genome);
  }
  GenomeOrigin origin;
  EXPECT_EQ(parse_genome(read_file(dir / "best.yaml"), "best.yaml", &origin), hall[0].genome);
  const auto value = [&](const std::string& key) {
    for (const auto& [k, v] : origin)
      if (k == key) return v;
    return std::string();
  };
  EXPECT_EQ(value("fitness"), fmt::format("{:.17g}", hall[0].fitness));
  EXPECT_EQ(value("evaluation_seed"), std::to_string(evo.held_out_seed()));
  EXPECT_EQ(value("generation"), std::to_string(hall[0].generation));
  // A genome enters once, and only when viable; the list is cut at the size.
  HallOfFame h(7);
  Evaluation viable;
  viable.viable = true;
  for (int i = 0; i < kHallOfFameSize + 3; ++i) {
    Genome g = each[0].genome;
    g.elements[0].coords[0] += i;
    viable.fitness = i;
    EXPECT_TRUE(h.add(g, i, viable));
    EXPECT_FALSE(h.add(g, i + 1, viable));
  }
  EXPECT_FALSE(h.add(each[1].genome, 1, Evaluation{}));
  ASSERT_EQ(h.entries().size(), std::size_t(kHallOfFameSize));
  EXPECT_EQ(h.entries()[0].fitness, kHallOfFameSize + 2);
  EXPECT_EQ(h.entries()[0].eval_seed, 7u);
  EXPECT_EQ(parse_fame_entries(h.to_yaml(), "h")[0].genome, h.entries()[0].genome);
  EXPECT_EQ(champions_up_to(read_file(dir / "champions.yaml"), 1).size(),
            read_file(dir / "champions.yaml").find("- {generation: 2,"));
  fs::remove_all(dir);
}

// A dealer that gives up one batch, as one stopped by a signal does (the MPI dealer).
class AbandoningDealer final : public TaskDealer {
 public:
  AbandoningDealer(TaskKind kind, int generation) : kind_(kind), generation_(generation) {}
  std::vector<TaskResult> run(const Evolution& evo, const TaskBatch& batch) const override {
    if (batch.kind == kind_ && batch.generation == generation_) throw BatchAbandoned(SIGTERM);
    return ThreadDealer().run(evo, batch);
  }

 private:
  TaskKind kind_;
  int generation_;
};

TEST(Evolution, AGenerationGivenUpEndsTheRunWithACheckpointOfTheOneBefore) {
  Experiment e = tiny();
  e.output.checkpoint_every = 3;  // generation 1 has a checkpoint only if the stop writes it
  const fs::path whole = temp_dir("whole_given_up"), dir = temp_dir("given_up");
  const EvolutionState ref = run_evolution(e, in(whole), make);
  const AbandoningDealer second(TaskKind::kNext, 2);
  RunOptions o = in(dir);
  o.dealer = &second;
  try {
    run_evolution(e, o, make);
    ADD_FAILURE() << "not interrupted";
  } catch (const Interrupted& i) {
    EXPECT_EQ(i.signal(), SIGTERM);
    EXPECT_EQ(i.dir(), dir);
    EXPECT_NE(std::string(i.what()).find("interrupted by SIGTERM after generation 1"),
              std::string::npos)
        << i.what();
  }
  EXPECT_TRUE(fs::exists(dir / "checkpoint_000001.yaml"));
  const std::string csv = read_file(dir / "generations.csv");
  EXPECT_EQ(csv.substr(csv.rfind('\n', csv.size() - 2) + 1, 2), "1,") << csv;
  const EvolutionState s = resume_evolution(read_run_experiment(dir), in(dir), make);
  EXPECT_EQ(population_hash(s.population), population_hash(ref.population));
  EXPECT_EQ(read_file(dir / "champion.yaml"), read_file(whole / "champion.yaml"));

  // Given up before the run writes: nothing to resume, nothing written.
  const AbandoningDealer initial(TaskKind::kInitial, 0);
  o.dir = temp_dir("given_up_first");
  o.dealer = &initial;
  try {
    run_evolution(e, o, make);
    ADD_FAILURE() << "not interrupted";
  } catch (const Interrupted& i) {
    EXPECT_TRUE(i.dir().empty());
    EXPECT_NE(std::string(i.what()).find("nothing was saved"), std::string::npos) << i.what();
  }
  EXPECT_FALSE(fs::exists(o.dir));
  fs::remove_all(whole);
  fs::remove_all(dir);
}

TEST(Evolution, ExistingRunDirectoryIsNotOverwritten) {
  const fs::path dir = temp_dir("existing");
  fs::create_directories(dir);
  write_file_atomic(dir / "keep.txt", "x");
  EXPECT_THROW(run_evolution(tiny(), in(dir), make), InputError);
  RunOptions force = in(dir);
  force.force = true;  // replaces only a run directory: this one is not
  EXPECT_THROW(run_evolution(tiny(), force, make), InputError);
  EXPECT_TRUE(fs::exists(dir / "keep.txt"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1);
  fs::remove_all(dir);
}

// Stopped before its first checkpoint: the run begins again where it is, removing nothing.
TEST(Evolution, ARunWithoutACheckpointBeginsAgainInPlace) {
  const fs::path dir = temp_dir("no_checkpoint");
  run_evolution(tiny(), in(dir), make);
  const std::string champion = read_file(dir / "champion.yaml");
  for (const auto& f : fs::directory_iterator(dir))
    if (f.path().filename().string().rfind("checkpoint_", 0) == 0) fs::remove(f.path());
  write_file_atomic(dir / "notes.txt", "mine");
  std::vector<std::string> notes;
  RunOptions o = in(dir);
  o.on_note = [&](const std::string& n) { notes.push_back(n); };
  const EvolutionState s = resume_evolution(read_run_experiment(dir), o, make);
  EXPECT_TRUE(s.finished);
  ASSERT_EQ(notes.size(), 1u);
  EXPECT_NE(notes[0].find("begins again"), std::string::npos) << notes[0];
  EXPECT_EQ(read_file(dir / "champion.yaml"), champion);
  EXPECT_EQ(read_file(dir / "notes.txt"), "mine");
  fs::remove_all(dir);
}

// An experiment's hash covers its values, not its descriptions: reworded comments leave a run
// the same experiment. A run whose checkpoints carry the hash of its experiment.yaml as
// written (comments included) resumes as well, to the same result.
TEST(Evolution, RunsAreMatchedByTheirValuesAndOlderRunsByTheirFile) {
  const Experiment e = tiny();
  EXPECT_EQ(experiment_hash(parse_experiment(experiment_values_yaml(e), "v", ".")),
            experiment_hash(e));
  Experiment other = e;
  other.model.physics.spring_k *= 2;
  EXPECT_NE(experiment_hash(other), experiment_hash(e));

  const fs::path whole = temp_dir("values_whole"), dir = temp_dir("values_file");
  run_evolution(e, in(whole), make);
  struct Stop {};
  EXPECT_THROW(run_evolution(e,
                             in(dir,
                                [](const GenerationStats& g, const EvolutionState&) {
                                  if (g.generation == 2) throw Stop{};
                                }),
                             make),
               Stop);
  const std::string file_hash = content_hash(read_file(dir / "experiment.yaml"));
  for (const auto& f : fs::directory_iterator(dir)) {
    if (f.path().filename().string().rfind("checkpoint_", 0) != 0) continue;
    Checkpoint c = parse_checkpoint(read_file(f.path()), f.path().string());
    c.experiment_hash = file_hash;
    write_file_atomic(f.path(), checkpoint_to_yaml(c));
  }
  const EvolutionState s = resume_evolution(read_run_experiment(dir), in(dir), make);
  EXPECT_TRUE(s.finished);
  EXPECT_EQ(read_file(dir / "champion.yaml"), read_file(whole / "champion.yaml"));
  fs::remove_all(whole);
  fs::remove_all(dir);
}

TEST(Evolution, EditedCheckpointIsRefusedByItsChecksum) {
  const EvolutionState s = after_generation_one();
  const std::string text = checkpoint_to_yaml({"0123456789abcdef", s, "generation\n0\n1\n", {}});
  EXPECT_NO_THROW(parse_checkpoint(text, "c.yaml"));
  std::string edited = text;
  const std::size_t at = edited.find("\ngeneration: 1\n");
  ASSERT_NE(at, std::string::npos);
  edited.replace(at, 15, "\ngeneration: -1\n");
  try {
    parse_checkpoint(edited, "c.yaml");
    ADD_FAILURE() << "an edited checkpoint was accepted";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("checksum: "), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("edited or damaged"), std::string::npos) << err.what();
  }
  // Without its checksum line, or truncated, it is refused as well.
  EXPECT_THROW(parse_checkpoint(text.substr(0, text.rfind("checksum: ")), "c.yaml"), InputError);
  EXPECT_THROW(parse_checkpoint(text.substr(0, text.size() / 2), "c.yaml"), InputError);
}

// Every run of the README's 40-run array gets a seed its own experiment.yaml accepts.
TEST(Evolution, RunIndexSeedsAreValidSeeds) {
  const Experiment paper =
      read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/paper_chemotaxis.yaml");
  for (int i = 0; i < 40; ++i) {
    Experiment e = paper;
    e.seed = run_index_seed(paper.seed, i);
    EXPECT_GE(e.seed, 0) << i;
    const Experiment back = parse_experiment(experiment_to_yaml(e), "run.yaml", ".");
    EXPECT_EQ(back.seed, e.seed) << i;
  }
  // The seeds that lie above 2e9 (runs 8, 17, 21, 33 and 34 of the array) are among them.
  int above = 0;
  for (int i = 0; i < 40; ++i) above += run_index_seed(paper.seed, i) > 2000000000;
  EXPECT_GE(above, 1);
}

}  // namespace
}  // namespace animat
