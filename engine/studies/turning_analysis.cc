#include "engine/studies/turning_analysis.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/statistics.h"
#include "engine/evaluation/evaluation_locomotion.h"
#include "engine/model/ordered_sum.h"

namespace animat {
namespace {

FoodParticle food_at(const StateView& s, double hx, double hy, double angle_deg, double distance) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  const double dx = std::cos(a) * hx - std::sin(a) * hy, dy = std::sin(a) * hx + std::cos(a) * hy;
  return {ordered_mean(s.x) + distance * dx, ordered_mean(s.y) + distance * dy};
}

double side_angle(FoodSide side, double angle_deg) {
  switch (side) {
    case FoodSide::kLeft:
      return angle_deg;  // counter-clockwise from the axis
    case FoodSide::kRight:
      return -angle_deg;
    case FoodSide::kFront:
      break;
  }
  return 0.0;
}

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.17g}", v) : "nan";
}

}  // namespace

std::string_view food_side_name(FoodSide s) {
  switch (s) {
    case FoodSide::kLeft:
      return "left";
    case FoodSide::kRight:
      return "right";
    case FoodSide::kFront:
      break;
  }
  return "front";
}

std::vector<double> TurningAnalysis::change_to_front(FoodSide side) const {
  const std::vector<double>& front = mean_activation[0];
  const std::vector<double>& other = mean_activation[static_cast<int>(side)];
  std::vector<double> d(front.size());
  for (std::size_t i = 0; i < d.size() && i < other.size(); ++i) d[i] = front[i] - other[i];
  return d;
}

TurningAnalysis analyze_turning(BodySimulation& sim, const ModelParams& p,
                                const TurningOptions& o) {
  TurningAnalysis a;
  ModelParams free = p;
  free.tests.locomotion_steps = o.free_steps;
  const LocomotionResult swim = run_locomotion_test(sim, free);
  if (swim.instability) {
    a.instability = swim.instability;
    return a;
  }
  a.heading_x = swim.heading_x;
  a.heading_y = swim.heading_y;
  sim.perturb(p.perturbation);  // the body and senses of the food tests
  const int n = sim.num_cells();
  const StateView s0 = sim.state();
  a.x.assign(s0.x.begin(), s0.x.end());
  a.y.assign(s0.y.begin(), s0.y.end());
  a.topology = topology_of(sim.scene());
  const SimulationSnapshot start = sim.snapshot();
  const double touch = p.physics.cell_radius + p.tests.food_radius;
  std::vector<double> expansion(n), contraction(n), activation(n), distance(n);
  for (const FoodSide side : kFoodSides) {
    const int k = static_cast<int>(side);
    sim.restore(start);
    a.food[k] =
        food_at(start.state, a.heading_x, a.heading_y, side_angle(side, o.angle_deg), o.distance);
    sim.food = a.food[k];
    std::vector<double>& mean = a.mean_activation[k];
    mean.assign(n, 0.0);
    for (int step = 0; step < o.average_steps; ++step) {
      // Distances where the cells sense the particle this step: the outputs answer those.
      const StateView s = sim.state();
      bool reached = false;
      for (int i = 0; i < n; ++i) {
        distance[i] = std::hypot(s.x[i] - a.food[k].x, s.y[i] - a.food[k].y);
        reached = reached || distance[i] <= touch;
      }
      if (!sim.step()) {
        a.instability = sim.instability();
        return a;
      }
      for (int i = 0; i < n; ++i) {
        expansion[i] = sim.controller().output(OutputRole::kExpansion, i);
        contraction[i] = sim.controller().output(OutputRole::kContraction, i);
        activation[i] = expansion[i] - contraction[i];
        mean[i] += activation[i] / o.average_steps;
      }
      if (side != FoodSide::kFront)
        a.turn[k - 1].push_back({step + 1, spearman(expansion, distance),
                                 spearman(contraction, distance), spearman(activation, distance),
                                 reached});
    }
  }
  sim.food.reset();
  return a;
}

std::string activation_change_csv(const TurningAnalysis& a) {
  std::string out = "cell,x,y,front,left,right,front_minus_left,front_minus_right\n";
  const std::vector<double> dl = a.change_to_front(FoodSide::kLeft);
  const std::vector<double> dr = a.change_to_front(FoodSide::kRight);
  for (std::size_t i = 0; i < a.mean_activation[0].size(); ++i)
    out += fmt::format("{},{:.17g},{:.17g},{},{},{},{},{}\n", i, a.x[i], a.y[i],
                       number(a.mean_activation[0][i]), number(a.mean_activation[1][i]),
                       number(a.mean_activation[2][i]), number(dl[i]), number(dr[i]));
  return out;
}

std::string turn_correlation_csv(const TurningAnalysis& a) {
  std::string out = "turn,step,expansion,contraction,activation,reached\n";
  for (int t = 0; t < 2; ++t)
    for (const TurnCorrelation& c : a.turn[t])
      out +=
          fmt::format("{},{},{},{},{},{}\n", t == 0 ? "left" : "right", c.step, number(c.expansion),
                      number(c.contraction), number(c.activation), c.reached ? 1 : 0);
  return out;
}

}  // namespace animat
