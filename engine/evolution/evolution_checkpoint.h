// Checkpoints of an evolution run: the whole EvolutionState (every genome with its
// evaluation, in shortest round-trip doubles) and the generations.csv rows so far, so a
// resumed run continues exactly where the uninterrupted one would be.
#pragma once

#include <string>
#include <string_view>

#include "engine/evolution/evolution.h"

namespace animat {

// 2: individuals keep eval_seed; 3: a checksum of the content, the last line.
inline constexpr int kCheckpointFormatVersion = 3;

struct Checkpoint {
  std::string experiment_hash;
  EvolutionState state;
  std::string generations_csv;  // header and one row per completed generation
};

// FNV-1a of the text, as 16 hex digits.
std::string content_hash(std::string_view text);

std::string checkpoint_to_yaml(const Checkpoint& c);
// Throws InputError "SOURCE:LINE:COL: key: problem", also when the content does not match its
// checksum (a file edited or damaged; version 2 files have none).
Checkpoint parse_checkpoint(std::string_view text, std::string_view source);

}  // namespace animat
