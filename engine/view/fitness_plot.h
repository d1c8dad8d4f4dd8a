// `animat plot`: best, mean and median fitness against generation, read from the
// generations.csv of a run directory written by `animat evolve` (engine/evolution/evolution_run.h).
#pragma once

#include <filesystem>
#include <string>

#include "engine/view/svg_chart.h"

namespace animat {

// Columns are found by their names in the header, so added columns do not break old plots.
// Throws InputError "FILE:LINE:COL: column: problem" on a missing or malformed file. An empty
// title becomes "fitness over generations, RUN_DIR (NAME)", NAME from experiment.yaml when it
// can be read.
Chart fitness_chart(const std::filesystem::path& run_dir, const std::string& title = "");
std::string fitness_plot_svg(const std::filesystem::path& run_dir, const std::string& title = "");

}  // namespace animat
