#include "engine/model/instability_guard.h"

#include <cmath>
#include "engine/model/ordered_sum.h"

#include <fmt/format.h>

namespace animat {

std::string Instability::describe() const {
  return fmt::format("unstable at step {}: {} of cell {} is {}", step, quantity, cell, value);
}

std::optional<Instability> check_stability(const StateView& s, const GuardParams& g, int step) {
  const int n = s.num_cells();
  if (n == 0) return std::nullopt;
  const double max_speed2 = g.max_speed * g.max_speed;
  const double cx = ordered_mean(s.x), cy = ordered_mean(s.y);
  const double max_extent2 = g.max_extent * g.max_extent;
  // The usual case in one pass with no early exit (it vectorises): a NaN or infinity anywhere
  // fails a comparison (an infinite position makes the centre, and so every offset, NaN), so
  // passing it with finite bounds means every check below passes too.
  if (std::isfinite(max_speed2) && std::isfinite(max_extent2)) {
    bool fine = true;
    for (int i = 0; i < n; ++i) {
      const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
      const double dx = s.x[i] - cx, dy = s.y[i] - cy;
      fine &= (v2 <= max_speed2) & (dx * dx + dy * dy <= max_extent2);
    }
    if (fine) return std::nullopt;
  }
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i]))
      return Instability{step, "position", i, s.x[i] + s.y[i]};
    if (!std::isfinite(s.vx[i]) || !std::isfinite(s.vy[i]))
      return Instability{step, "velocity", i, s.vx[i] + s.vy[i]};
  }
  for (int i = 0; i < n; ++i) {
    const double v2 = s.vx[i] * s.vx[i] + s.vy[i] * s.vy[i];
    if (v2 > max_speed2) return Instability{step, "speed", i, std::sqrt(v2)};
    const double dx = s.x[i] - cx, dy = s.y[i] - cy;
    if (dx * dx + dy * dy > max_extent2)
      return Instability{step, "extent", i, std::sqrt(dx * dx + dy * dy)};
  }
  return std::nullopt;
}

}  // namespace animat
