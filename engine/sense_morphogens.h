// Maternal morphogens (MODEL.md section 3): point sources around the zygote, sensed by each
// cell during development as c_k = max(0, 1 - dist_k / range).
#pragma once

#include <array>
#include <cmath>
#include <numbers>

#include "genome/genome_element.h"

namespace animat {

inline constexpr int kNumMorphogens = 3;

struct MorphogenParams {
  double source_radius = 50.0;                          // u, distance of each source from the zygote
  std::array<double, kNumMorphogens> angles_deg = {90.0, 210.0, 330.0};  // degrees
  double range = 150.0;                                 // u, distance where a morphogen reaches 0
};

// Concentrations of the three morphogens at (x, y), relative to the zygote at (0, 0).
inline std::array<double, kNumMorphogens> morphogens_at(double x, double y, const MorphogenParams& p) {
  std::array<double, kNumMorphogens> c{};
  for (int k = 0; k < kNumMorphogens; ++k) {
    const double a = p.angles_deg[k] * std::numbers::pi / 180.0;
    const double d = std::hypot(x - p.source_radius * std::cos(a), y - p.source_radius * std::sin(a));
    c[k] = std::max(0.0, 1.0 - d / p.range);
  }
  return c;
}

}  // namespace animat
