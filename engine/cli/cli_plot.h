// `animat plot RUN_DIR --svg OUT [--title T]`: fitness over generations of an evolution run
// (engine/view/fitness_plot.h) as an SVG file.
#pragma once

#include <CLI/CLI.hpp>

namespace animat {

void add_plot_command(CLI::App& app);

}  // namespace animat
