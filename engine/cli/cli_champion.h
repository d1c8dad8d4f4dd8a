// What `animat replay` and `animat analyze` start from: a genome file (an evolved champion or
// any genome) and the experiment it is run under. The experiment is --experiment FILE, else the
// experiment.yaml beside the genome (a run directory), else the file its origin.experiment
// names (relative to the genome: a shipped reference champion), else the embedded quick
// experiment.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"
#include "genome/genome.h"

namespace animat {

struct ChampionOptions {
  std::string genome;
  std::string experiment;
  std::vector<std::string> set;
  std::optional<std::uint64_t> eval_seed;
};

struct Champion {
  Genome genome;
  Experiment experiment;
  std::optional<double> recorded_fitness;  // origin.fitness, when evolved under this experiment
  std::uint64_t eval_seed = 0;             // origin.evaluation_seed unless --eval-seed
  std::optional<int> run_seed;             // origin.seed: the seed of the run that evolved it
};

// Adds the genome argument and --experiment, --set, --eval-seed to a command.
void add_champion_options(CLI::App& cmd, ChampionOptions& o);

// Throws InputError on a bad file. A note on stderr when the genome was evolved under another
// experiment (its recorded fitness then does not apply).
Champion load_champion(const ChampionOptions& o);

// The experiment's components; the GRN controller in-process, so its state can be recorded
// (the first-party plugin computes the same, bit for bit).
const Components& champion_components(const Experiment& e);

// "recorded 5.94305: identical", or both values in full where they differ (a build or solver
// that does not reproduce the run).
std::string recorded_fitness_note(double recorded, double now);

}  // namespace animat
