#include "engine/evolution/evolution.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <numeric>

#include <fmt/format.h>

#include "base/input_error.h"
#include "base/statistics.h"

namespace animat {
namespace {

using Clock = std::chrono::steady_clock;

// Streams of the run's seed: the seed search, and offspring (generation, slot, attempt).
constexpr std::uint64_t kSeedSearch = 0x5eed;
constexpr std::uint64_t kOffspring = 0x0ff5;
constexpr std::uint64_t kEvaluation = 0xe7a1;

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

}  // namespace

Evolution::Evolution(const Experiment& e, const Components& make) : e_(e), parts_(make.parts(e_)) {}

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
  const std::uint64_t run = static_cast<std::uint64_t>(e_.seed);
  long long evaluations = 0, viable = 0;
  // Seed search in fixed chunks, the first viable genome by trial index (thread-independent).
  constexpr int kChunk = 16;
  Individual seed;
  int found = -1;
  for (int first = 0; first < ga.seed_trials && found < 0; first += kChunk) {
    const int count = std::min(kChunk, ga.seed_trials - first);
    std::vector<Individual> trial(count);
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < count; ++k) {
      Rng rng(derive_seed(run, {kSeedSearch, static_cast<std::uint64_t>(first + k)}));
      trial[k].genome = random_genome(ga.random_genome, rng);
      trial[k].eval_seed =
          derive_seed(run, {kSeedSearch, kEvaluation, static_cast<std::uint64_t>(first + k)});
      trial[k].eval = evaluate(trial[k].genome, e_, *parts_, trial[k].eval_seed);
    }
    for (int k = 0; k < count && found < 0; ++k) {
      ++evaluations;
      if (!trial[k].eval.viable) continue;
      ++viable;
      found = first + k;
      seed = trial[k];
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
  }
  s.population.assign(ga.population, seed);
  std::vector<long long> evals(ga.population, 0), ok(ga.population, 0);
#pragma omp parallel for schedule(dynamic)
  for (int i = 1; i < ga.population; ++i) {
    for (int a = 0; a < ga.offspring_attempts; ++a) {
      Rng rng(slot_seed(0, i, a));
      Individual child{seed.genome, {}};
      mutate(child.genome, ga.mutation, rng);
      child.eval_seed = evaluation_seed(0, rng);
      child.eval = evaluate(child.genome, e_, *parts_, child.eval_seed);
      ++evals[i];
      s.population[i] = std::move(child);
      if (s.population[i].eval.viable) {
        ++ok[i];
        break;
      }
    }
  }
  evaluations += std::accumulate(evals.begin(), evals.end(), 0LL);
  viable += std::accumulate(ok.begin(), ok.end(), 0LL);
  update_champion(s);
  return stats(s, evaluations, viable, seconds_since(begin));
}

GenerationStats Evolution::next(EvolutionState& s) const {
  const auto begin = Clock::now();
  const GaParams& ga = e_.ga;
  const int g = s.generation + 1;
  const std::vector<int> order = ranking(s.population);
  const std::vector<Individual>& parents = s.population;
  std::vector<Individual> children(ga.population);
  for (int i = 0; i < ga.elitism; ++i) children[i] = parents[order[i]];
  std::vector<long long> evals(ga.population, 0), ok(ga.population, 0);
  const bool reevaluate = shared_placements();
#pragma omp parallel for schedule(dynamic)
  for (int i = reevaluate ? 0 : ga.elitism; i < ga.population; ++i) {
    if (i < ga.elitism) {  // an elite, measured again on this generation's placements
      children[i].eval_seed = generation_seed(g);
      children[i].eval = evaluate(children[i].genome, e_, *parts_, children[i].eval_seed);
      ++evals[i];
      ok[i] += children[i].eval.viable;
      continue;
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
      child.eval = evaluate(child.genome, e_, *parts_, child.eval_seed);
      ++evals[i];
      children[i] = std::move(child);
      if (children[i].eval.viable) {
        ++ok[i];
        break;
      }
    }
  }
  s.population = std::move(children);
  s.generation = g;
  update_champion(s);
  if (s.generation - s.champion_generation >= ga.plateau_generations) {
    s.finished = true;
    s.stop_reason = fmt::format("best fitness stable for {} generations", ga.plateau_generations);
  } else if (s.generation >= ga.max_generations) {
    s.finished = true;
    s.stop_reason = fmt::format("reached ga.max_generations = {}", ga.max_generations);
  }
  return stats(s, std::accumulate(evals.begin(), evals.end(), 0LL),
               std::accumulate(ok.begin(), ok.end(), 0LL), seconds_since(begin));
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
