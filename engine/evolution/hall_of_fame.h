// What a run keeps of its best genomes besides champion.yaml (engine/evolution/evolution_run.h):
//   champions.yaml     each generation's best individual, one line a generation (appended), with
//                      its fitness on that generation's food placements
//   hall_of_fame.yaml  the kHallOfFameSize best of those genomes (distinct), best first, each
//                      scored again on the run's held-out placements (one evaluation seed for
//                      all), so that their fitnesses compare; best.yaml is its first
// Each entry holds the generation, the fitness, the evaluation seed and the genome as a YAML flow
// mapping; `animat genome --from-run RUN_DIR --generation G` (or --rank K) writes one out as a
// genome file that replay and assay read, and that reproduces its fitness.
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
  // Entries are scored on the food placements of `held_out_seed`.
  explicit HallOfFame(std::uint64_t held_out_seed = 0) : held_out_seed_(held_out_seed) {}
  std::uint64_t held_out_seed() const { return held_out_seed_; }
  // Whether `genome` is in.
  bool contains(const Genome& genome) const;
  // `genome`, the best of generation `generation`, enters with `held_out`, its evaluation on the
  // held-out placements, unless it is in already or not viable there; the kHallOfFameSize best
  // stay. Returns whether it entered.
  bool add(const Genome& genome, int generation, const Evaluation& held_out);
  std::string to_yaml() const;
  const std::vector<FameEntry>& entries() const { return entries_; }
  void set_entries(std::vector<FameEntry> e) { entries_ = std::move(e); }

 private:
  std::uint64_t held_out_seed_;
  std::vector<FameEntry> entries_;  // best first
};

}  // namespace animat
