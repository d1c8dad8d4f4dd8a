#include "engine/cli/cli_genome.h"

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/evolution/evolution_run.h"
#include "engine/evolution/hall_of_fame.h"
#include "engine/model/sense_morphogens.h"
#include "genome/genome_file.h"
#include "genome/genome_random.h"
#include "genome/grn_batch.h"
#include "genome/grn_describe.h"
#include "genome/grn_viability.h"

namespace animat {
namespace {

struct GenomeOptions {
  std::string file;
  bool random = false;
  bool demo = false;
  std::uint64_t seed = 1;
  std::uint64_t index = 0;
  std::string out;
  int steps = 200;
  int max_trials = 100000;
  std::string from_run;
  std::optional<int> generation, rank;
};

Genome random_from_seed(std::uint64_t seed, std::uint64_t trial) {
  return random_genome_at(RandomGenomeParams{}, seed, trial);
}

void print_cells(const GrnBatch<double>& grn, int step) {
  for (int j = 0; j < grn.num_cells(); ++j) {
    std::string line = fmt::format("step {:4d} cell {}  outputs", step, j);
    for (int o = 0; o < kNumOutputs; ++o)
      line += fmt::format(" {}={:.4f}", output_role_name(o), grn.output(o, j));
    line += "  products";
    for (int r = 0; r < grn.num_kept(); ++r) line += fmt::format(" {:.4f}", grn.products()(r, j));
    fmt::print("{}\n", line);
  }
}

void run_demo(const GenomeOptions& o) {
  const GrnParams params;
  for (int trial = 0; trial < o.max_trials; ++trial) {
    const Genome g = random_from_seed(o.seed, trial);
    const Network net = decode(g, params);
    if (!has_input_output_paths(net)) continue;
    fmt::print("seed {}: random genome {} is the first to pass viability check (i)\n\n", o.seed,
               trial);
    fmt::print("{}\n{}\n", genome_to_yaml(g), describe_network(g, net));

    // Three cells of radius 8 u in a triangle around the zygote's position.
    const double pos[3][2] = {{0.0, 9.2}, {-8.0, -4.6}, {8.0, -4.6}};
    GrnBatch<double> grn(net, 3);
    grn.set_num_cells(3);
    const MorphogenSources sources{MorphogenParams{}};
    for (int j = 0; j < 3; ++j) {
      for (int k = 0; k < kNumMorphogens; ++k)
        grn.input(k, j) = sources.at(k, pos[j][0], pos[j][1]);
      grn.input(static_cast<int>(InputRole::kBias), j) = 1.0;
    }
    std::string names;
    for (int k : net.kept) names += fmt::format(" p{}", k);
    fmt::print("GRN of a 3-cell toy body (no physics, no diffusion); simulated products:{}\n",
               names);
    // Printed at 1, 2, 5, 10, 20, 50, ... steps and at the last one.
    for (int s = 1, next = 1, k = 0; s <= o.steps; ++s) {
      grn.step();
      if (s == next || s == o.steps) print_cells(grn, s);
      if (s == next) next = (k % 3 == 1 ? 5 * next / 2 : 2 * next), ++k;
    }
    return;
  }
  throw InputError(fmt::format("--seed {}: no viable genome in {} trials", o.seed, o.max_trials));
}

// A genome of a run's champions.yaml (--generation) or hall_of_fame.yaml (--rank), as a genome
// file whose origin names the run's experiment, so that replay and assay take it as it was.
std::string genome_of_run(const GenomeOptions& o) {
  namespace fs = std::filesystem;
  const fs::path dir = o.from_run;
  const Experiment e = read_run_experiment(dir);
  const fs::path file = dir / (o.rank ? "hall_of_fame.yaml" : "champions.yaml");
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec)))
    throw InputError(
        fmt::format("{}: {}", file.string(),
                    fs::exists(fs::symlink_status(file, ec))
                        ? "not a regular file; run files are never read through links"
                        : "missing (a run of an older animat keeps only champion.yaml)"));
  const std::string read = read_file(file);
  const std::string_view text = o.rank ? std::string_view(read) : complete_champion_lines(read);
  const std::vector<FameEntry> entries =
      text.empty() ? std::vector<FameEntry>{} : parse_fame_entries(text, file.string());
  const FameEntry* found = nullptr;
  if (o.rank) {
    if (*o.rank > static_cast<int>(entries.size()))
      throw InputError(
          fmt::format("--rank {}: {} holds {} genomes", *o.rank, file.string(), entries.size()));
    found = &entries[*o.rank - 1];
  } else {
    for (const FameEntry& f : entries)
      if (f.generation == *o.generation) found = &f;
    if (!found)
      throw InputError(entries.empty()
                           ? fmt::format("--generation {}: {} holds no generation yet",
                                         *o.generation, file.string())
                           : fmt::format("--generation {}: not in {} (generations {} to {})",
                                         *o.generation, file.string(), entries.front().generation,
                                         entries.back().generation));
  }
  // origin.experiment is read relative to the genome file: written relative to where the file
  // goes (the current folder for standard output), so that the two can move together.
  const fs::path base =
      o.out.empty() ? fs::current_path() : fs::absolute(fs::path(o.out)).parent_path();
  std::error_code ec_relative;
  fs::path named = fs::relative(fs::absolute(dir / "experiment.yaml"), base, ec_relative);
  if (ec_relative || named.empty()) named = fs::absolute(dir / "experiment.yaml");
  const GenomeOrigin origin{{"experiment", named.generic_string()},
                            {"experiment_hash", evaluation_hash(e)},
                            {"generation", std::to_string(found->generation)},
                            {"fitness", fmt::format("{:.17g}", found->fitness)},
                            {"seed", std::to_string(e.seed)},
                            {"evaluation_seed", std::to_string(found->eval_seed)}};
  return genome_to_yaml(found->genome, origin);
}

void run_genome(const GenomeOptions& o) {
  check_output_file(o.out);
  if (o.demo) return run_demo(o);
  if (!o.from_run.empty()) {
    const std::string text = genome_of_run(o);
    if (o.out.empty())
      std::cout << text;
    else
      write_file_atomic(o.out, text);
    return;
  }
  if (o.random) {
    const Genome g = random_from_seed(o.seed, o.index);
    if (o.out.empty()) {
      std::cout << genome_to_yaml(g);
    } else {
      write_genome_file(o.out, g);
      fmt::print(stderr, "wrote {} ({} elements)\n", o.out, g.elements.size());
    }
    return;
  }
  const Genome g = read_genome_file(o.file);
  fmt::print("{}", describe_network(g, decode(g, GrnParams{})));
}

}  // namespace

void add_genome_command(CLI::App& app) {
  auto o = std::make_shared<GenomeOptions>();
  CLI::App* cmd =
      app.add_subcommand("genome", "Random genomes, decoded networks, and the GRN demo");
  cmd->add_option("file", o->file, "Genome file (YAML) whose decoded network to print");
  auto* random =
      cmd->add_flag("--random", o->random, "Write a random genome (to stdout, or --out)");
  auto* demo =
      cmd->add_flag("--demo", o->demo, "Find a viable random genome and run its GRN on 3 cells");
  cmd->add_option("--seed", o->seed, "Seed of the random genome")->capture_default_str();
  cmd->add_option("--index", o->index,
                  "Which genome of the seed's sequence --random writes (the index that "
                  "`animat crossval --genomes` reports)")
      ->capture_default_str();
  cmd->add_option("--out,-o", o->out, "File to write the random genome to (replaced atomically)");
  cmd->add_option("--steps", o->steps, "GRN steps run by --demo")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  auto* from =
      cmd->add_option("--from-run", o->from_run,
                      "Write a genome of this run directory (with --generation or --rank)");
  auto* generation = cmd->add_option("--generation", o->generation,
                                     "the best individual of this generation (champions.yaml)");
  auto* rank = cmd->add_option("--rank", o->rank,
                               "the K-th best genome of the whole run (hall_of_fame.yaml), 1: best")
                   ->check(CLI::Range(1, kHallOfFameSize));
  generation->needs(from);
  rank->needs(from);
  generation->excludes(rank);
  from->excludes(random)->excludes(demo);
  random->excludes(demo);
  cmd->callback([o] {
    if (!o->from_run.empty() && !o->generation && !o->rank)
      throw CLI::ValidationError("genome", "--from-run needs --generation G or --rank K");
    if (!o->from_run.empty() && !o->file.empty())
      throw CLI::ValidationError("genome", "a FILE cannot be combined with --from-run");
    if (!o->random && !o->demo && o->file.empty() && o->from_run.empty())
      throw CLI::ValidationError("genome", "give a genome FILE, --random, --demo or --from-run");
    if (!o->file.empty() && (o->random || o->demo))
      throw CLI::ValidationError("genome", "a FILE cannot be combined with --random or --demo");
    run_genome(*o);
  });
}

}  // namespace animat
