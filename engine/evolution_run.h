// An evolution run in its run directory:
//   experiment.yaml   the resolved experiment (what --resume reads back)
//   generations.csv   one row per generation
//   champion.yaml     the best genome so far, with the experiment's hash
//   evolve.log        spdlog log of the run
//   checkpoint_NNNNNN.yaml   every output.checkpoint_every generations, the last two kept
// Every file is written atomically. A run killed at any moment resumes from its newest
// readable checkpoint and reproduces the uninterrupted run exactly.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "engine/evolution.h"

namespace animat {

struct RunOptions {
  std::filesystem::path dir;
  bool force = false;  // replace an existing run directory
  // Called after every generation (progress display); not called from worker threads.
  std::function<void(const GenerationStats&, const EvolutionState&)> on_generation;
};

// FNV-1a of the resolved experiment text, as 16 hex digits.
std::string experiment_hash(const Experiment& e);

// Starts a new run in o.dir (refused if it exists, unless force) and runs it to the end.
EvolutionState run_evolution(const Experiment& e, const RunOptions& o, const Components& make);

// Continues the run in o.dir from its newest checkpoint; a finished run is returned as is.
EvolutionState resume_evolution(const RunOptions& o, const Components& make);

std::string generations_csv_header();
std::string generations_csv_row(const GenerationStats& g);

}  // namespace animat
