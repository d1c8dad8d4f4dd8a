// `animat assay GENOME [--experiment FILE] [--placements N] [--seed S] [--csv OUT]`: the
// chemotaxis assay of a genome (engine/evaluation/assay.h): its score card, held-out food
// placements with and without the signal, a foraging run, and the verdict.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_assay_command(CLI::App& app);

}  // namespace animat
