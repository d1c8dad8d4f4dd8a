// What a run keeps of its best genomes besides champion.yaml (engine/evolution/evolution_run.h):
//   champions.yaml     each generation's best individual, one line a generation (appended)
//   hall_of_fame.yaml  the kHallOfFameSize best viable genomes of the whole run, best first
// Each entry holds the generation, the fitness, the evaluation seed and the genome as a YAML flow
// mapping; `animat genome --from-run RUN_DIR --generation G` (or --rank K) writes one out as a
// genome file that replay and assay read.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/evolution/evolution.h"

namespace animat {

inline constexpr int kHallOfFameSize = 10;

struct FameEntry {
  int generation = 0;
  double fitness = 0.0;
  std::uint64_t eval_seed = 0;
  Genome genome;
};

// One line of champions.yaml, "- {generation: G, ...}\n".
std::string champion_line(const FameEntry& e);
// Entries of a champions.yaml or hall_of_fame.yaml; InputError "FILE:LINE:COL: key: problem".
std::vector<FameEntry> parse_fame_entries(std::string_view text, std::string_view source);
// The whole lines of champions.yaml: a last line without its newline is an append that a killed
// process left torn, and no reader takes it.
std::string_view complete_champion_lines(std::string_view text);
// The lines of champions.yaml up to generation `last` (what a resume from there keeps).
std::string champions_up_to(std::string_view text, int last);

// hall_of_fame.yaml of these entries.
std::string fame_yaml(const std::vector<FameEntry>& entries);

class HallOfFame {
 public:
  // The viable individuals of generation `generation` enter; a genome already in keeps its
  // highest fitness (an elite is measured again every generation).
  void add(const std::vector<Individual>& population, int generation);
  // Only the entries of generations up to `last` (a resume from there).
  void keep_up_to(int last);
  std::string to_yaml() const;
  const std::vector<FameEntry>& entries() const { return entries_; }
  void set_entries(std::vector<FameEntry> e) { entries_ = std::move(e); }

 private:
  std::vector<FameEntry> entries_;  // best first
};

}  // namespace animat
