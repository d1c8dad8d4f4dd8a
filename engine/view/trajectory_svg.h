// Pictures of the assay's food runs: where the body started (its cells and its heading), the
// whole path of its centre of mass, where it ended, the particle and the reach of its signal,
// with a scale bar. One standalone SVG per run, or several side by side at one scale.
#pragma once

#include <span>
#include <string>

#include "engine/evaluation/assay.h"

namespace animat {

struct TrajectoryRun {
  const Assay* assay = nullptr;
  int placement = 0;
  bool signal = true;  // the run with the signal, or blind
};

// Side by side, all at the scale that fits the largest, each panel `size` px square. Each run's
// placement must be one whose path the assay kept (AssayParams::kept_paths).
std::string trajectory_svg(std::span<const TrajectoryRun> runs, double size = 420,
                           const std::string& title = "");

}  // namespace animat
