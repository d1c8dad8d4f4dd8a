// `animat analyze GENOME [--experiment FILE] --out DIR`: the paper's turning analyses (Figs 7
// and 8, engine/studies/turning_analysis.h) as SVG and CSV.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_analyze_command(CLI::App& app);

}  // namespace animat
