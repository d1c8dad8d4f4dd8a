#include "engine/cli/cli_genome.h"

#include <cstdint>
#include <iostream>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "base/atomic_file.h"
#include "base/input_error.h"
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

void run_genome(const GenomeOptions& o) {
  check_output_file(o.out);
  if (o.demo) return run_demo(o);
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
  random->excludes(demo);
  cmd->callback([o] {
    if (!o->random && !o->demo && o->file.empty())
      throw CLI::ValidationError("genome", "give a genome FILE, --random or --demo");
    if (!o->file.empty() && (o->random || o->demo))
      throw CLI::ValidationError("genome", "a FILE cannot be combined with --random or --demo");
    run_genome(*o);
  });
}

}  // namespace animat
