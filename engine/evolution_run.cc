#include "engine/evolution_run.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <memory>
#include <system_error>

#include <fmt/format.h>

#include "engine/evolution_checkpoint.h"
#include "genome/atomic_file.h"
#include "genome/genome_file.h"
#include "genome/input_error.h"

namespace animat {
namespace {

namespace fs = std::filesystem;

fs::path checkpoint_path(const fs::path& dir, int generation) {
  return dir / fmt::format("checkpoint_{:06d}.yaml", generation);
}

std::vector<fs::path> checkpoints(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& f : fs::directory_iterator(dir, ec)) {
    const std::string name = f.path().filename().string();
    if (name.rfind("checkpoint_", 0) == 0 && f.path().extension() == ".yaml")
      out.push_back(f.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class Run {
 public:
  Run(const Experiment& e, const RunOptions& o, const Components& make)
      : e_(e), o_(o), evolution_(e, make), hash_(experiment_hash(e)) {
    logger_ = std::make_shared<spdlog::logger>("evolve",
                                               std::make_shared<spdlog::sinks::basic_file_sink_mt>(
                                                   (o.dir / "evolve.log").string(), false));
    logger_->flush_on(spdlog::level::info);
  }

  EvolutionState fresh() {
    logger_->info("run '{}' seed {} backend {} population {}: searching a seed genome", e_.name,
                  e_.seed, e_.backend, e_.ga.population);
    EvolutionState s;
    csv_ = generations_csv_header();
    const GenerationStats g = evolution_.start(s);
    logger_->info("seed genome: random genome {} ({} elements, {} cells, fitness {:.6g})",
                  s.seed_trial, s.population[0].genome.elements.size(), s.population[0].eval.cells,
                  s.population[0].eval.fitness);
    after_generation(s, g);
    return loop(s);
  }

  EvolutionState resumed(Checkpoint c) {
    csv_ = c.generations_csv;
    EvolutionState s = std::move(c.state);
    logger_->info("resumed at generation {} (best fitness {:.6g})", s.generation,
                  s.champion.eval.fitness);
    write_file_atomic(o_.dir / "generations.csv", csv_);
    return loop(s);
  }

 private:
  EvolutionState loop(EvolutionState& s) {
    while (!s.finished) after_generation(s, evolution_.next(s));
    logger_->info("finished at generation {}: {}; best fitness {:.6g} (generation {})",
                  s.generation, s.stop_reason, s.champion.eval.fitness, s.champion_generation);
    return s;
  }

  void after_generation(EvolutionState& s, const GenerationStats& g) {
    csv_ += generations_csv_row(g);
    write_file_atomic(o_.dir / "generations.csv", csv_);
    // With shared placements the champion is measured again every generation.
    if (s.champion_generation == s.generation || e_.ga.placements == FoodPlacements::kGeneration) {
      const GenomeOrigin origin{{"experiment_hash", hash_},
                                {"generation", std::to_string(s.champion_generation)},
                                {"fitness", fmt::format("{:.17g}", s.champion.eval.fitness)},
                                {"seed", std::to_string(e_.seed)},
                                {"evaluation_seed", std::to_string(s.champion.eval_seed)}};
      write_file_atomic(o_.dir / "champion.yaml", genome_to_yaml(s.champion.genome, origin));
    }
    if (s.finished || s.generation % e_.output.checkpoint_every == 0) {
      write_file_atomic(checkpoint_path(o_.dir, s.generation),
                        checkpoint_to_yaml({hash_, s, csv_}));
      std::vector<fs::path> all = checkpoints(o_.dir);
      for (std::size_t k = 0; k + 2 < all.size(); ++k) fs::remove(all[k]);
    }
    logger_->info(
        "generation {} best {:.6g} mean {:.6g} median {:.6g} viable {:.2f} evaluations {} "
        "in {:.2f} s",
        g.generation, g.best, g.mean, g.median, g.viable_fraction, g.evaluations, g.seconds);
    if (o_.on_generation) o_.on_generation(g, s);
  }

  Experiment e_;
  RunOptions o_;
  Evolution evolution_;
  std::string hash_;
  std::string csv_;
  std::shared_ptr<spdlog::logger> logger_;
};

}  // namespace

std::string experiment_hash(const Experiment& e) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char c : experiment_to_yaml(e)) h = (h ^ c) * 1099511628211ull;
  return fmt::format("{:016x}", h);
}

std::string generations_csv_header() {
  return "generation,best_fitness,mean_fitness,median_fitness,viable_fraction,mean_genome_size,"
         "mean_cells,evaluations,seconds,evaluations_per_second\n";
}

std::string generations_csv_row(const GenerationStats& g) {
  return fmt::format("{},{:.17g},{:.17g},{:.17g},{:.6g},{:.6g},{:.6g},{},{:.3f},{:.3f}\n",
                     g.generation, g.best, g.mean, g.median, g.viable_fraction, g.mean_genome_size,
                     g.mean_cells, g.evaluations, g.seconds,
                     g.seconds > 0 ? g.evaluations / g.seconds : 0.0);
}

EvolutionState run_evolution(const Experiment& e, const RunOptions& o, const Components& make) {
  std::error_code ec;
  if (fs::exists(o.dir, ec)) {
    if (!o.force)
      throw InputError(fmt::format(
          "{}: run directory exists (use --resume {} to continue it, or --force to replace it)",
          o.dir.string(), o.dir.string()));
    fs::remove_all(o.dir, ec);
    if (ec) throw InputError(fmt::format("{}: cannot remove: {}", o.dir.string(), ec.message()));
  }
  fs::create_directories(o.dir, ec);
  if (ec) throw InputError(fmt::format("{}: cannot create: {}", o.dir.string(), ec.message()));
  Experiment resolved = e;
  write_file_atomic(o.dir / "experiment.yaml", experiment_to_yaml(resolved));
  return Run(resolved, o, make).fresh();
}

EvolutionState resume_evolution(const RunOptions& o, const Components& make) {
  const fs::path file = o.dir / "experiment.yaml";
  if (!fs::exists(file))
    throw InputError(fmt::format("{}: not a run directory (no experiment.yaml)", o.dir.string()));
  const Experiment e = read_experiment_file(file);
  const std::string hash = experiment_hash(e);
  std::vector<fs::path> all = checkpoints(o.dir);
  // Newest first; a checkpoint is only ever replaced atomically, but one from another
  // experiment, or damaged by hand, is skipped with a note in the log.
  for (auto it = all.rbegin(); it != all.rend(); ++it) {
    Checkpoint c;
    try {
      c = parse_checkpoint(read_file(*it), it->string());
    } catch (const InputError&) {
      continue;
    }
    if (c.experiment_hash != hash) continue;
    if (c.state.finished) return c.state;
    return Run(e, o, make).resumed(std::move(c));
  }
  // Killed before the first checkpoint: start again (the result is the same).
  RunOptions again = o;
  again.force = true;
  return run_evolution(e, again, make);
}

}  // namespace animat
