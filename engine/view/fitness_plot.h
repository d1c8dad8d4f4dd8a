// `animat plot`: fitness against generation, read from the generations.csv of run directories
// written by `animat evolve` (engine/evolution/evolution_run.h). One run: the best so far (a
// line), each generation's best (points), the mean with a band of one standard deviation, the
// median. Several runs: each run's best so far, and their median with the band from the lowest
// to the highest, over the generations every run has reached.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "engine/view/svg_chart.h"

namespace animat {

// Columns are found by their names in the header, so added columns do not break old plots.
// Throws InputError "FILE:LINE:COL: column: problem" on a missing or malformed file. An empty
// title becomes "fitness over generations, RUN_DIR (NAME)", NAME from experiment.yaml when it
// can be read.
Chart fitness_chart(const std::filesystem::path& run_dir, const std::string& title = "");
// Several runs (one: as above); an empty title becomes "best fitness so far, N runs".
Chart fitness_chart(const std::vector<std::filesystem::path>& run_dirs,
                    const std::string& title = "");
std::string fitness_plot_svg(const std::vector<std::filesystem::path>& run_dirs,
                             const std::string& title = "");

}  // namespace animat
