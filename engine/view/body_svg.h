// Figure-style SVG pictures of a body: springs, outline, chambers and cells filled by a colour
// per cell, optionally the food particle, the centre-of-mass trail and a label. Used by the
// replay's frames and by the analyses' pictures (the paper's Figs 3-7).
#pragma once

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/body/body_simulation.h"
#include "engine/view/replay_recorder.h"

namespace animat {

struct BodyPicture {
  std::span<const float> x, y;  // u
  const ReplayTopology* topology = nullptr;
  std::vector<std::string> fill;  // colour of each cell
  double cell_radius = 1.0;       // u
  std::optional<FoodParticle> food;
  double food_radius = 0.0;                      // u
  std::vector<std::pair<double, double>> trail;  // u, centre of mass so far
  std::string label;
  // Turned so that this direction (e.g. the main axis) points up; none: as simulated.
  std::optional<std::pair<double, double>> up;
};

// Activation e - c in [-1, 1]: blue (contraction), green (rest), red (expansion) [paper Figs 3-6].
std::string activation_color(double a);
// A change around 0 on [-scale, scale]: white (none), blue (lower), red (higher) [paper Fig 7].
std::string change_color(double d, double scale);

// One picture as a <g> element of the given size, at (left, top); `scale` (px per u) 0: fit.
std::string body_svg_group(const BodyPicture& b, double left, double top, double width,
                           double height, double scale = 0);
// Pictures side by side in one standalone SVG document, all at the scale that fits the largest
// (so that sizes compare, as in a figure's sequence of snapshots).
std::string body_svg(std::span<const BodyPicture> pictures, double width = 320, double height = 320,
                     const std::string& title = "");

}  // namespace animat
