// Checkpoints of an evolution run: the whole EvolutionState (every genome with its
// evaluation, in shortest round-trip doubles) and the generations.csv rows so far, so a
// resumed run continues exactly where the uninterrupted one would be.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/evolution/evolution.h"
#include "engine/evolution/hall_of_fame.h"

namespace animat {

// 2: individuals keep eval_seed; 3: a checksum of the content, the last line.
inline constexpr int kCheckpointFormatVersion = 3;

struct Checkpoint {
  std::string experiment_hash;
  EvolutionState state;
  std::string generations_csv;  // header and one row per completed generation
  // hall_of_fame.yaml as of this generation (older versions: none), read and checked with the
  // rest, so a resume refuses a bad one before anything in the run changes.
  std::optional<std::vector<FameEntry>> hall_of_fame;
};

// FNV-1a of the text, as 16 hex digits.
std::string content_hash(std::string_view text);

std::string checkpoint_to_yaml(const Checkpoint& c);
// Throws InputError "SOURCE:LINE:COL: key: problem", also when the content does not match its
// checksum (a file edited or damaged), and for the versions before checksums, which cannot be
// told from an edited file.
Checkpoint parse_checkpoint(std::string_view text, std::string_view source);

// Refuses (InputError naming `source`) a checkpoint that cannot be of a run of `e`: another
// population size, a generation past ga.max_generations, a seed trial past ga.seed_trials.
void check_checkpoint(const Checkpoint& c, const Experiment& e, std::string_view source);

}  // namespace animat
