#include "engine/studies/turning_analysis.h"

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "base/statistics.h"
#include "engine/body/controller_grn.h"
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
  sim.perturb(p.perturbation, o.eval_seed);  // the body and senses of the food tests
  const int n = sim.num_cells();
  const StateView s0 = sim.state();
  a.x.assign(s0.x.begin(), s0.x.end());
  a.y.assign(s0.y.begin(), s0.y.end());
  a.topology = topology_of(sim.scene());
  const SimulationSnapshot start = sim.snapshot();
  const double touch = p.physics.cell_radius + p.tests.food_radius;
  std::vector<double> expansion(n), contraction(n), activation(n), distance(n);
  // The cells off the outline, and the diffusive products of a GRN with their sums over the
  // steps of a turn (sum, steps where the correlation was defined).
  std::vector<char> on_outline(n, 0);
  for (int e : sim.scene().outline)
    on_outline[sim.scene().springs[e].a] = on_outline[sim.scene().springs[e].b] = 1;
  std::vector<int> inner;
  for (int i = 0; i < n; ++i)
    if (!on_outline[i]) inner.push_back(i);
  a.inner_cells = static_cast<int>(inner.size());
  // The controller is the simulation's own, replaced at each restore: asked for at each step.
  const auto grn_of = [&] { return dynamic_cast<const GrnController<float>*>(&sim.controller()); };
  const std::vector<int> diffusive =
      grn_of() ? grn_of()->grn().diffusive_rows() : std::vector<int>{};
  struct Sums {
    std::array<double, 4> sum{};
    std::array<int, 4> count{};  // all left, all right, inner left, inner right
  };
  std::vector<Sums> sums(diffusive.size());
  std::vector<double> conc(n), inner_conc(inner.size()), inner_distance(inner.size());
  // Mean concentration of each diffusive product in each cell, left and right runs.
  std::array<std::vector<double>, 2> side_mean;
  for (auto& m : side_mean) m.assign(diffusive.size() * n, 0.0);
  const auto add = [](Sums& t, int at, double r) {
    if (!std::isfinite(r)) return;
    t.sum[at] += r;
    ++t.count[at];
  };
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
      if (side == FoodSide::kFront) continue;
      a.turn[k - 1].push_back({step + 1, spearman(expansion, distance),
                               spearman(contraction, distance), spearman(activation, distance),
                               reached});
      for (std::size_t d = 0; d < sums.size(); ++d) {
        const auto products = grn_of()->grn().products();  // rows products, columns cells
        for (int i = 0; i < n; ++i) {
          conc[i] = products(diffusive[d], i);
          side_mean[k - 1][d * n + i] += conc[i] / o.average_steps;
        }
        add(sums[d], k - 1, spearman(conc, distance));
        if (inner.size() < 3) continue;
        for (std::size_t j = 0; j < inner.size(); ++j) {
          inner_conc[j] = conc[inner[j]];
          inner_distance[j] = distance[inner[j]];
        }
        add(sums[d], 2 + k - 1, spearman(inner_conc, inner_distance));
      }
    }
  }
  for (std::size_t d = 0; d < sums.size(); ++d) {
    ProductCorrelation& c = a.products.emplace_back();
    c.row = diffusive[d];
    const auto mean_of = [&](int at) {
      return sums[d].count[at] > 0 ? sums[d].sum[at] / sums[d].count[at] : NAN;
    };
    c.all = {mean_of(0), mean_of(1)};
    c.inner = {mean_of(2), mean_of(3)};
    // Left minus right against the place across the axis, from the centre of mass.
    std::vector<double> diff(n), across(n), inner_diff, inner_across;
    const double cx = ordered_mean(start.state.x), cy = ordered_mean(start.state.y);
    for (int i = 0; i < n; ++i) {
      diff[i] = side_mean[0][d * n + i] - side_mean[1][d * n + i];
      across[i] = a.heading_x * (start.state.y[i] - cy) - a.heading_y * (start.state.x[i] - cx);
    }
    for (int i : inner) {
      inner_diff.push_back(diff[i]);
      inner_across.push_back(across[i]);
    }
    c.side = spearman(diff, across);
    c.side_inner = inner.size() >= 3 ? spearman(inner_diff, inner_across) : NAN;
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

std::string product_correlation_csv(const TurningAnalysis& a) {
  std::string out = "product_row,left_all,right_all,left_inner,right_inner,side,side_inner\n";
  for (const ProductCorrelation& c : a.products)
    out +=
        fmt::format("{},{},{},{},{},{},{}\n", c.row, number(c.all[0]), number(c.all[1]),
                    number(c.inner[0]), number(c.inner[1]), number(c.side), number(c.side_inner));
  return out;
}

}  // namespace animat
