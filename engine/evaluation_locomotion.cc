#include "engine/evaluation_locomotion.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace animat {
namespace {

struct Centre {
  double x, y;
};

Centre centre_of_mass(const BodyState& s) {
  return {s.x.mean(), s.y.mean()};  // cells have equal mass
}

}  // namespace

bool development_settled(const BodySimulation& sim, const ModelParams& p) {
  return sim.last_division_step() < p.development.steps - p.tests.settle_steps;
}

LocomotionResult run_locomotion_test(BodySimulation& sim, const ModelParams& p) {
  LocomotionResult r;
  const int n = sim.num_cells();
  const int steps = p.tests.locomotion_steps;
  const int window = std::min(p.tests.heading_window, steps);
  std::vector<double> lo(2 * n, 1e300), hi(2 * n, -1e300);  // expansion, contraction per cell
  const Centre start = centre_of_mass(sim.state());
  Centre heading_from = start;
  for (int s = 0; s < steps; ++s) {
    if (s == steps - window) heading_from = centre_of_mass(sim.state());
    if (!sim.step()) {
      r.instability = sim.instability();
      return r;
    }
    for (int i = 0; i < n; ++i) {
      const double e = sim.controller().output(OutputRole::kExpansion, i);
      const double c = sim.controller().output(OutputRole::kContraction, i);
      lo[2 * i] = std::min(lo[2 * i], e);
      hi[2 * i] = std::max(hi[2 * i], e);
      lo[2 * i + 1] = std::min(lo[2 * i + 1], c);
      hi[2 * i + 1] = std::max(hi[2 * i + 1], c);
    }
  }
  const Centre end = centre_of_mass(sim.state());
  r.displacement = std::hypot(end.x - start.x, end.y - start.y);
  const double hx = end.x - heading_from.x, hy = end.y - heading_from.y;
  if (const double len = std::hypot(hx, hy); len > 0) {
    r.heading_x = hx / len;
    r.heading_y = hy / len;
  }
  for (int k = 0; k < 2 * n; ++k)
    if (hi[k] - lo[k] > p.tests.min_output_variation) r.outputs_vary = true;
  return r;
}

}  // namespace animat
