// Checkpoints of an evolution run: the whole EvolutionState (every genome with its
// evaluation, in shortest round-trip doubles) and the generations.csv rows so far, so a
// resumed run continues exactly where the uninterrupted one would be.
#pragma once

#include <string>
#include <string_view>

#include "engine/evolution.h"

namespace animat {

inline constexpr int kCheckpointFormatVersion = 2;  // 2: individuals keep eval_seed

struct Checkpoint {
  std::string experiment_hash;
  EvolutionState state;
  std::string generations_csv;  // header and one row per completed generation
};

std::string checkpoint_to_yaml(const Checkpoint& c);
// Throws InputError "SOURCE:LINE:COL: key: problem".
Checkpoint parse_checkpoint(std::string_view text, std::string_view source);

}  // namespace animat
