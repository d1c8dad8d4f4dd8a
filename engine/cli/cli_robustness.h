// `animat robustness`: the assay of a genome swept over a perturbation's size.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_robustness_command(CLI::App& app);

}  // namespace animat
