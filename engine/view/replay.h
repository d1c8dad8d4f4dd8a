// A replay: one genome's evaluation re-simulated under an experiment, deterministically (the
// same food placements as when it was evaluated, from its evaluation seed), and recorded. All
// phases are recorded even when a viability check fails (the verdict stays the same).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "base/provenance.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"
#include "engine/evaluation/evaluation_result.h"
#include "engine/view/replay_recorder.h"
#include "genome/genome.h"

namespace animat {

struct Replay {
  std::string title, experiment, backend, controller;
  std::optional<double> recorded_fitness;  // from the champion file's origin, if any
  Evaluation evaluation;                   // of this re-simulation
  double cell_radius = 0.0, food_radius = 0.0, signal_range = 0.0;  // u
  int stride = 1;                                                   // steps between frames
  ReplayChannels channels;
  std::vector<ReplayPhase> phases;
  ProvenanceFields provenance;  // the program that re-simulated it
};

Replay record_replay(const Genome& genome, const Experiment& e, const Components& c,
                     std::uint64_t eval_seed, int stride);

}  // namespace animat
