// `animat replay GENOME [--experiment FILE] (--html OUT | --svg-frames STEPS --out DIR)`:
// re-simulates a genome's evaluation and writes a self-contained HTML viewer or SVG snapshots.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_replay_command(CLI::App& app);

}  // namespace animat
