// `animat crossval FILE [--csv OUT] [--genomes N]`: runs the experiment's scene on every
// backend of crossval.backends and compares them (engine/studies/crossval.h).
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_crossval_command(CLI::App& app);

}  // namespace animat
