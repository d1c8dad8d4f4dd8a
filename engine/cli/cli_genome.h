// `animat genome`: write a random genome, print a genome file's decoded network, or run the
// demo (a viable random genome on a 3-cell toy body).
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_genome_command(CLI::App& app);

}  // namespace animat
