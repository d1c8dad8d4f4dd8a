// Maternal morphogens (docs/model.md section 3): point sources around the zygote, sensed by each
// cell during development as c_k = max(0, 1 - dist_k / range).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "genome/genome_element.h"

namespace animat {

inline constexpr int kNumMorphogens = 3;

struct MorphogenParams {
  double source_radius = 50.0;
  std::array<double, kNumMorphogens> angles_deg = {90.0, 210.0, 330.0};
  double range = 150.0;

  // The one description of the keys (development.morphogens.*).
  template <typename Keys>
  void describe(Keys& k) {
    k("source_radius", source_radius, "u", "distance of the sources from the zygote", 0);
    k("angles_deg", angles_deg, "degrees", "directions of the three sources", -360, 360);
    k("range", range, "u", "distance at which a morphogen reaches 0", 1e-9);
  }
};

// Source positions (u), relative to the zygote at (0, 0); computed once, sensed every step.
struct MorphogenSources {
  std::array<double, kNumMorphogens> x{}, y{};
  double range = 150.0;

  explicit MorphogenSources(const MorphogenParams& p) : range(p.range) {
    for (int k = 0; k < kNumMorphogens; ++k) {
      const double a = p.angles_deg[k] * std::numbers::pi / 180.0;
      x[k] = p.source_radius * std::cos(a);
      y[k] = p.source_radius * std::sin(a);
    }
  }

  double at(int k, double px, double py) const {
    const double dx = px - x[k], dy = py - y[k];
    return std::max(0.0, 1.0 - std::sqrt(dx * dx + dy * dy) / range);
  }
};

}  // namespace animat
