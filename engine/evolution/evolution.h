// The generational GA of docs/model.md section 13: a viable seed genome found by random search, an
// initial population of its mutants, then tournament selection, elitism, crossover and
// mutation, non-viable offspring replaced. Every random number derives from the run's seed,
// the generation, the slot and the attempt, so results are the same for any thread count.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/evaluation/evaluator.h"

namespace animat {

struct Individual {
  Genome genome;
  Evaluation eval;
  std::uint64_t eval_seed = 0;  // the seed its evaluation used: a replay places the same food
};

// Random genome `trial` of the seed search of a run of `e` (e.seed), with the seed of its
// evaluation, not yet evaluated: the seed genome is the first viable trial.
Individual seed_trial(const Experiment& e, int trial);

// Summary of one generation (a row of generations.csv).
struct GenerationStats {
  int generation = 0;
  double best = 0.0, mean = 0.0, median = 0.0;
  double stddev = 0.0, min = 0.0;  // population standard deviation (divided by n), lowest
  double best_so_far = 0.0;        // the highest best of this and every earlier generation
  double viable_fraction = 0.0;    // viable evaluations / all evaluations of the generation
  double mean_genome_size = 0.0;   // elements
  double mean_cells = 0.0;
  long long evaluations = 0;
  double seconds = 0.0;
};

// The whole state of a run between generations: what a checkpoint holds.
struct EvolutionState {
  int generation = 0;  // generations completed (0: the initial population)
  std::vector<Individual> population;
  Individual champion;
  int champion_generation = 0;
  int seed_trial = -1;  // which random genome became the seed genome
  bool finished = false;
  std::string stop_reason;
};

// One parallel region of the GA: `count` independent tasks over one context, task k making the
// individual of one trial or slot (with its replacement attempts). A task's result depends on
// the batch and k alone, so tasks may run in any order, on any thread or process.
enum class TaskKind : std::uint8_t {
  kSeedTrial,  // random genome first + k of the seed search
  kInitial,    // slot first + k of generation 0: mutants of context[0], the seed genome
  kNext,       // slot first + k of `generation`: an elite measured again, or an offspring of
               // the parents in context
};

struct TaskBatch {
  TaskKind kind = TaskKind::kSeedTrial;
  int generation = 0;
  int first = 0, count = 0;
  std::vector<Individual> context;
};

struct TaskResult {
  Individual individual;
  long long evaluations = 0, viable = 0;
};

class Evolution;

// Thrown by a dealer that gave up a batch on a request to stop (a signal, to this process or to
// another of the run): the state the batch began from is unchanged, so the run can end with a
// checkpoint of it at once instead of after the batch.
class BatchAbandoned : public std::runtime_error {
 public:
  explicit BatchAbandoned(int signal) : std::runtime_error("batch abandoned"), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

// Runs the tasks of a batch and returns their results in task order (or throws BatchAbandoned).
class TaskDealer {
 public:
  virtual ~TaskDealer() = default;
  virtual std::vector<TaskResult> run(const Evolution& evolution, const TaskBatch& batch) const = 0;
};

// Runs task(0) ... task(count - 1) on this process's OpenMP threads (`threads` of them, 0: as
// many as OpenMP gives), in any order; the first exception goes on from here after the loop. The
// GA's thread pool: ThreadDealer deals its batches to it.
void run_parallel(int count, int threads, const std::function<void(int)>& task);

// The OpenMP threads of this process.
class ThreadDealer final : public TaskDealer {
 public:
  std::vector<TaskResult> run(const Evolution& evolution, const TaskBatch& batch) const override;
};

class Evolution {
 public:
  Evolution(const Experiment& e, const Components& make);
  // Tasks go to `dealer` (it must outlive this) instead of this process's threads.
  void set_dealer(const TaskDealer& dealer) { dealer_ = &dealer; }
  // Task k of a batch (what a dealer calls, on whichever worker).
  TaskResult run_task(const TaskBatch& batch, int k) const;
  const Experiment& experiment() const { return e_; }

  // Seed-genome search and the initial population (generation 0). Throws InputError when no
  // viable seed genome is found within ga.seed_trials.
  GenerationStats start(EvolutionState& s) const;
  // One generation; sets s.finished (with the reason) on a plateau or at the maximum.
  GenerationStats next(EvolutionState& s) const;

  // The evaluation seed of the run's held-out food placements, on which the hall of fame scores
  // its genomes: of no generation, so common to all.
  std::uint64_t held_out_seed() const;
  // `genome` evaluated on the held-out placements, in this thread.
  Evaluation evaluate_held_out(const Genome& genome) const;

  // Order of fitness, best first; ties keep the lower index first.
  static std::vector<int> ranking(const std::vector<Individual>& pop);

 private:
  std::uint64_t slot_seed(int generation, int slot, int attempt) const;
  bool shared_placements() const;
  // The seed that places a generation's food particles when they are shared.
  std::uint64_t generation_seed(int generation) const;
  // An offspring's evaluation seed: the generation's, or its own from `rng`.
  std::uint64_t evaluation_seed(int generation, Rng& rng) const;
  GenerationStats stats(const EvolutionState& s, long long evaluations, long long viable,
                        double seconds) const;
  void update_champion(EvolutionState& s) const;

  Experiment e_;
  std::unique_ptr<const Parts> parts_;  // configured once for the whole run
  const TaskDealer* dealer_;
};

// Ends the run of `s` (s.finished, with the reason) where the GA stops it: a plateau of
// ga.plateau_generations without a better champion, or ga.max_generations reached. Every
// generation and every resumed checkpoint passes through it.
void stop_where_due(EvolutionState& s, const GaParams& ga);

// A hash of every genome and fitness of the population (the determinism tests' fingerprint).
std::uint64_t population_hash(const std::vector<Individual>& pop);

}  // namespace animat
