#include "engine/evolution/evolution.h"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>

#include <fmt/format.h>

#include "base/first_error.h"
#include "base/input_error.h"
#include "base/statistics.h"

namespace animat {
namespace {

using Clock = std::chrono::steady_clock;

// Streams of the run's seed: the seed search, and offspring (generation, slot, attempt).
constexpr std::uint64_t kSeedSearch = 0x5eed;
constexpr std::uint64_t kOffspring = 0x0ff5;
constexpr std::uint64_t kEvaluation = 0xe7a1;
constexpr std::uint64_t kHeldOut = 0x4e1d;

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

int tournament(const std::vector<Individual>& pop, int size, Rng& rng) {
  int best = -1;
  for (int k = 0; k < size; ++k) {
    const int i = static_cast<int>(rng.uniform_int(0, static_cast<std::int64_t>(pop.size()) - 1));
    if (best < 0 || pop[i].eval.fitness > pop[best].eval.fitness ||
        (pop[i].eval.fitness == pop[best].eval.fitness && i < best))
      best = i;
  }
  return best;
}

const ThreadDealer kThreads;

// Every number of an evaluation goes into checkpoints, whose readers accept finite numbers only:
// a non-finite one (an overflowing fitness setting, a task plugin's NaN) ends the run here,
// before anything of it is written.
void check_finite(const std::vector<TaskResult>& results, const TaskBatch& batch,
                  const Experiment& e) {
  for (std::size_t k = 0; k < results.size(); ++k) {
    const Evaluation& ev = results[k].individual.eval;
    const auto bad = [&](std::string_view what, double v) {
      throw InputError(fmt::format(
          "{}: fitness: generation {}, individual {}: {} is {}, not a finite number within "
          "+-1e300 (do the "
          "fitness.* values overflow? does a task plugin return it?); the run cannot go on",
          e.location("fitness"), batch.generation, batch.first + static_cast<int>(k), what, v));
    };
    // Past 1e300 the generation's mean would overflow to inf in generations.csv.
    if (!(std::abs(ev.fitness) <= 1e300)) bad("the fitness", ev.fitness);
    if (!std::isfinite(ev.displacement)) bad("the displacement", ev.displacement);
    for (const double r : ev.remaining)
      if (!std::isfinite(r)) bad("a remaining food distance", r);
  }
}

}  // namespace

Individual seed_trial(const Experiment& e, int trial) {
  const std::uint64_t run = static_cast<std::uint64_t>(e.seed);
  Individual out;
  Rng rng(derive_seed(run, {kSeedSearch, static_cast<std::uint64_t>(trial)}));
  out.genome = random_genome(e.ga.random_genome, rng);
  out.eval_seed = derive_seed(run, {kSeedSearch, kEvaluation, static_cast<std::uint64_t>(trial)});
  return out;
}

void run_parallel(int count, int threads, const std::function<void(int)>& task) {
  FirstError error;
  const int n = threads > 0 ? threads : omp_get_max_threads();
#pragma omp parallel for schedule(dynamic) num_threads(n)
  for (int k = 0; k < count; ++k) error.run([&] { task(k); });
  error.rethrow();
}

std::vector<TaskResult> ThreadDealer::run(const Evolution& evolution,
                                          const TaskBatch& batch) const {
  std::vector<TaskResult> out(batch.count);
  run_parallel(batch.count, 0, [&](int k) { out[k] = evolution.run_task(batch, k); });
  return out;
}

Evolution::Evolution(const Experiment& e, const Components& make)
    : e_(e), parts_(make.parts(e_)), dealer_(&kThreads) {}

TaskResult Evolution::run_task(const TaskBatch& b, int k) const {
  const GaParams& ga = e_.ga;
  TaskResult r;
  Individual& out = r.individual;
  // Viability (iv), the GA's own: from generation ga.no_lines_from on a line is not viable, from
  // ga.chambers_from on a body without a chamber.
  const auto from = [&](int g) { return g >= 0 && b.generation >= g; };
  const bool no_lines = from(ga.no_lines_from), chambers = from(ga.chambers_from);
  const auto counted = [&](Individual& ind) {
    ind.eval = evaluate(ind.genome, e_, *parts_, ind.eval_seed);
    Evaluation& v = ind.eval;
    const bool refused = v.viable && ((no_lines && v.line) || (chambers && v.chambers == 0));
    if (refused) {  // what a non-viable individual keeps (evaluator.cc)
      v.viable = false;
      v.reason = chambers && v.chambers == 0
                     ? fmt::format("(iv) no chamber, from generation {} on", ga.chambers_from)
                     : fmt::format("(iv) a line, from generation {} on", ga.no_lines_from);
      v.fitness = v.displacement = 0.0;
      v.remaining = {};
      v.food_steps = {};
    }
    ++r.evaluations;
    r.viable += ind.eval.viable;
    return ind.eval.viable;
  };
  const int i = b.first + k;
  if (b.kind == TaskKind::kSeedTrial) {
    out = seed_trial(e_, i);
    counted(out);
    return r;
  }
  if (b.kind == TaskKind::kInitial) {
    for (int a = 0; a < ga.offspring_attempts; ++a) {
      Rng rng(slot_seed(0, i, a));
      out = Individual{b.context[0].genome, {}};
      mutate(out.genome, ga.mutation, rng);
      out.eval_seed = evaluation_seed(0, rng);
      if (counted(out)) break;
    }
    return r;
  }
  const int g = b.generation;
  const std::vector<Individual>& parents = b.context;
  if (i < ga.elitism) {  // an elite, measured again on this generation's placements
    out = parents[ranking(parents)[i]];
    out.eval_seed = generation_seed(g);
    counted(out);
    return r;
  }
  for (int a = 0; a < ga.offspring_attempts; ++a) {
    Rng rng(slot_seed(g, i, a));
    Individual child;
    const int p1 = tournament(parents, ga.tournament, rng);
    if (rng.bernoulli(ga.crossover_share)) {
      const int p2 = tournament(parents, ga.tournament, rng);
      child.genome = crossover(parents[p1].genome, parents[p2].genome, ga.mutation, rng);
    } else {
      child.genome = parents[p1].genome;
    }
    mutate(child.genome, ga.mutation, rng);
    child.eval_seed = evaluation_seed(g, rng);
    const bool viable = counted(child);
    out = std::move(child);
    if (viable) break;
  }
  return r;
}

std::uint64_t Evolution::slot_seed(int generation, int slot, int attempt) const {
  return derive_seed(static_cast<std::uint64_t>(e_.seed),
                     {kOffspring, static_cast<std::uint64_t>(generation),
                      static_cast<std::uint64_t>(slot), static_cast<std::uint64_t>(attempt)});
}

std::uint64_t Evolution::evaluation_seed(int generation, Rng& rng) const {
  const std::uint64_t own = rng.next();  // drawn in both modes: the offspring stream is the same
  return shared_placements() ? generation_seed(generation) : own;
}

std::vector<int> Evolution::ranking(const std::vector<Individual>& pop) {
  std::vector<int> order(pop.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return pop[a].eval.fitness > pop[b].eval.fitness; });
  return order;
}

bool Evolution::shared_placements() const {
  return e_.ga.placements == FoodPlacements::kGeneration;
}

std::uint64_t Evolution::generation_seed(int generation) const {
  return derive_seed(static_cast<std::uint64_t>(e_.seed),
                     {kEvaluation, static_cast<std::uint64_t>(generation)});
}

std::uint64_t Evolution::held_out_seed() const {
  return derive_seed(static_cast<std::uint64_t>(e_.seed), {kHeldOut, kEvaluation});
}

Evaluation Evolution::evaluate_held_out(const Genome& genome) const {
  return evaluate(genome, e_, *parts_, held_out_seed());
}

// Shared placements: the best of this generation, on its placements; champion_generation is
// when that genome became the best (a plateau is a best individual that nothing displaces).
// Own placements: the best fitness ever recorded.
void Evolution::update_champion(EvolutionState& s) const {
  const Individual& best = s.population[ranking(s.population)[0]];
  if (shared_placements()) {
    if (best.genome != s.champion.genome) s.champion_generation = s.generation;
    s.champion = best;
  } else if (s.champion.genome.elements.empty() || best.eval.fitness > s.champion.eval.fitness) {
    s.champion = best;
    s.champion_generation = s.generation;
  }
}

GenerationStats Evolution::stats(const EvolutionState& s, long long evaluations, long long viable,
                                 double seconds) const {
  GenerationStats g;
  g.generation = s.generation;
  std::vector<double> f;
  double size = 0, cells = 0;
  for (const Individual& ind : s.population) {
    f.push_back(ind.eval.fitness);
    size += static_cast<double>(ind.genome.elements.size());
    cells += ind.eval.cells;
  }
  const double n = static_cast<double>(s.population.size());
  g.best = *std::max_element(f.begin(), f.end());
  g.mean = mean(f);
  g.median = median(f);
  g.min = *std::min_element(f.begin(), f.end());
  double squares = 0.0;
  for (const double v : f) squares += (v - g.mean) * (v - g.mean);
  g.stddev = std::sqrt(squares / n);
  g.viable_fraction = evaluations ? static_cast<double>(viable) / evaluations : 1.0;
  g.mean_genome_size = size / n;
  g.mean_cells = cells / n;
  g.evaluations = evaluations;
  g.seconds = seconds;
  return g;
}

GenerationStats Evolution::start(EvolutionState& s) const {
  const auto begin = Clock::now();
  const GaParams& ga = e_.ga;
  long long evaluations = 0, viable = 0;
  // Seed search in fixed chunks, the first viable genome by trial index (thread-independent).
  constexpr int kChunk = 16;
  Individual seed;
  int found = -1;
  for (int first = 0; first < ga.seed_trials && found < 0; first += kChunk) {
    TaskBatch trials{TaskKind::kSeedTrial, 0, first, std::min(kChunk, ga.seed_trials - first), {}};
    const std::vector<TaskResult> trial = dealer_->run(*this, trials);
    check_finite(trial, trials, e_);
    for (int k = 0; k < trials.count && found < 0; ++k) {
      ++evaluations;
      if (!trial[k].individual.eval.viable) continue;
      ++viable;
      found = first + k;
      seed = trial[k].individual;
    }
  }
  if (found < 0)
    throw InputError(fmt::format("{}: ga.seed_trials: no viable seed genome in {} random genomes",
                                 e_.location("ga.seed_trials"), ga.seed_trials));
  s = EvolutionState{};
  s.seed_trial = found;
  if (shared_placements()) {  // the seed genome too is measured on the generation's placements
    seed.eval_seed = generation_seed(0);
    seed.eval = evaluate(seed.genome, e_, *parts_, seed.eval_seed);
    ++evaluations;
    check_finite({TaskResult{seed, 1, 1}}, {TaskKind::kInitial, 0, 0, 1, {}}, e_);
  }
  s.population.assign(ga.population, seed);
  const TaskBatch initial{TaskKind::kInitial, 0, 1, ga.population - 1, {seed}};
  const std::vector<TaskResult> slots = dealer_->run(*this, initial);
  check_finite(slots, initial, e_);
  for (int k = 0; k < initial.count; ++k) {
    s.population[initial.first + k] = slots[k].individual;
    evaluations += slots[k].evaluations;
    viable += slots[k].viable;
  }
  update_champion(s);
  return stats(s, evaluations, viable, seconds_since(begin));
}

GenerationStats Evolution::next(EvolutionState& s) const {
  const auto begin = Clock::now();
  const GaParams& ga = e_.ga;
  const int g = s.generation + 1;
  const std::vector<int> order = ranking(s.population);
  std::vector<Individual> children(ga.population);
  for (int i = 0; i < ga.elitism; ++i) children[i] = s.population[order[i]];
  const int first = shared_placements() ? 0 : ga.elitism;
  const TaskBatch offspring{TaskKind::kNext, g, first, ga.population - first, s.population};
  const std::vector<TaskResult> slots = dealer_->run(*this, offspring);
  check_finite(slots, offspring, e_);
  long long evaluations = 0, viable = 0;
  for (int k = 0; k < offspring.count; ++k) {
    children[first + k] = slots[k].individual;
    evaluations += slots[k].evaluations;
    viable += slots[k].viable;
  }
  s.population = std::move(children);
  s.generation = g;
  // A generation without one viable individual (viability (iv) on a population that cannot
  // grow the shape it asks for) has nothing to select from: the run ends there, its champion
  // the previous generation's.
  const bool extinct = std::none_of(s.population.begin(), s.population.end(),
                                    [](const Individual& ind) { return ind.eval.viable; });
  if (!extinct) update_champion(s);
  if (extinct) {
    s.finished = true;
    s.stop_reason = fmt::format(
        "the population died out (no viable individual in generation {}, {} offspring tried)", g,
        evaluations);
  } else {
    stop_where_due(s, ga);
  }
  return stats(s, evaluations, viable, seconds_since(begin));
}

void stop_where_due(EvolutionState& s, const GaParams& ga) {
  if (s.generation - s.champion_generation >= ga.plateau_generations) {
    s.finished = true;
    s.stop_reason = fmt::format("best fitness stable for {} generations", ga.plateau_generations);
  } else if (s.generation >= ga.max_generations) {
    s.finished = true;
    s.stop_reason = fmt::format("reached ga.max_generations = {}", ga.max_generations);
  }
}

std::uint64_t population_hash(const std::vector<Individual>& pop) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  const auto mix = [&h](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const Individual& ind : pop) {
    mix(&ind.eval.fitness, sizeof(double));
    for (const Element& el : ind.genome.elements) {
      mix(&el.type, sizeof(el.type));
      mix(&el.sign, sizeof(el.sign));
      mix(el.coords.data(), sizeof(double) * el.coords.size());
      mix(&el.role, sizeof(el.role));
    }
  }
  return h;
}

}  // namespace animat
