#include "engine/evaluation/evaluation_locomotion.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "engine/model/ordered_sum.h"

namespace animat {
namespace {

struct Centre {
  double x, y;
};

Centre centre_of_mass(const StateView& s) {
  return {ordered_mean(s.x), ordered_mean(s.y)};  // cells have equal mass
}

// Viability (iii): per cell, the range of the expansion and contraction outputs seen so far.
class OutputRange {
 public:
  explicit OutputRange(int cells) : lo_(2 * cells, 1e300), hi_(2 * cells, -1e300) {}

  // Takes the outputs after a step; true once some output's range exceeds min_variation.
  bool add(const CellController& c, double min_variation) {
    bool varies = false;
    for (std::size_t i = 0; i < lo_.size() / 2; ++i) {
      const int cell = static_cast<int>(i);
      const double e = c.output(OutputRole::kExpansion, cell);
      const double k = c.output(OutputRole::kContraction, cell);
      lo_[2 * i] = std::min(lo_[2 * i], e);
      hi_[2 * i] = std::max(hi_[2 * i], e);
      lo_[2 * i + 1] = std::min(lo_[2 * i + 1], k);
      hi_[2 * i + 1] = std::max(hi_[2 * i + 1], k);
      varies = varies || hi_[2 * i] - lo_[2 * i] > min_variation ||
               hi_[2 * i + 1] - lo_[2 * i + 1] > min_variation;
    }
    return varies;
  }

 private:
  std::vector<double> lo_, hi_;  // expansion, contraction of each cell
};

}  // namespace

bool development_settled(const BodySimulation& sim, const ModelParams& p) {
  return sim.last_division_step() < p.development.steps - p.tests.settle_steps;
}

LocomotionResult run_locomotion_test(BodySimulation& sim, const ModelParams& p) {
  LocomotionResult r;
  const int n = sim.num_cells();
  const int steps = p.tests.locomotion_steps;
  const int window = std::min(p.tests.heading_window, steps);
  const int checked_from = actuation_window_start(p);
  OutputRange range(n);
  bool varies = false;
  const Centre start = centre_of_mass(sim.state());
  Centre heading_from = start;
  for (int s = 0; s < steps; ++s) {
    if (s == steps - window) heading_from = centre_of_mass(sim.state());
    if (!sim.step()) {
      r.instability = sim.instability();
      return r;
    }
    if (s >= checked_from) varies = range.add(sim.controller(), p.tests.min_output_variation);
  }
  const Centre end = centre_of_mass(sim.state());
  r.displacement = std::hypot(end.x - start.x, end.y - start.y);
  const double hx = end.x - heading_from.x, hy = end.y - heading_from.y;
  if (const double len = std::hypot(hx, hy); len > 0) {
    r.heading_x = hx / len;
    r.heading_y = hy / len;
  }
  r.outputs_vary = varies;
  return r;
}

int actuation_window_start(const ModelParams& p) {
  const int steps = p.tests.locomotion_steps;
  const int window = static_cast<int>(std::ceil(p.tests.actuation_window * steps - 1e-9));
  return steps - std::clamp(window, 1, steps);
}

bool outputs_vary_in_locomotion_test(BodySimulation& sim, const ModelParams& p) {
  OutputRange range(sim.num_cells());
  const int checked_from = actuation_window_start(p);
  bool varies = false;
  int s = 0;
  sim.run_controller_ahead(p.tests.locomotion_steps, [&](const CellController& c) {
    if (s++ >= checked_from) varies = range.add(c, p.tests.min_output_variation);
    return !varies;
  });
  return varies;
}

}  // namespace animat
