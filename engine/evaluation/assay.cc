#include "engine/evaluation/assay.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "base/rng.h"
#include "engine/evaluation/evaluation_food.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"

namespace animat {
namespace {

// Seed streams of the assay, apart from every stream evolution derives from its run seed.
constexpr std::uint64_t kAssayPlacements = 0xa55a7001;
constexpr std::uint64_t kAssayForaging = 0xa55a7002;

constexpr double kDegrees = 180.0 / std::numbers::pi;

struct Point {
  double x = 0.0, y = 0.0;
};

Point centre(const BodySimulation& sim) {
  return {sim.state().x.mean(), sim.state().y.mean()};
}

// The adult body at the end of test 1, as the evaluation simulates it.
struct Adult {
  std::unique_ptr<BodySimulation> sim;
  LocomotionResult test1;
  SimulationSnapshot end_of_test1;
};

Adult grow_adult(const Genome& genome, const Experiment& e, const Components& c) {
  Adult a;
  a.sim = std::make_unique<BodySimulation>(e.model, c.backend(e.backend, e),
                                           c.controller(e.scene.controller, e, genome));
  if (e.scene.start == SceneStart::kZygote) {
    a.sim->start_zygote();
    a.sim->develop();
  } else {
    a.sim->start_adult(scene_body(e));
  }
  a.test1 = run_locomotion_test(*a.sim, e.model);
  a.end_of_test1 = a.sim->snapshot();
  return a;
}

double body_length(const BodyState& s, double cell_radius) {
  double longest = 0.0;
  for (Eigen::Index i = 0; i < s.x.size(); ++i)
    for (Eigen::Index j = i + 1; j < s.x.size(); ++j)
      longest = std::max(longest, std::hypot(s.x[i] - s.x[j], s.y[i] - s.y[j]));
  return longest + 2.0 * cell_radius;
}

// Signed angle (radians, counter-clockwise positive) from (ax, ay) to (bx, by).
double angle_between(double ax, double ay, double bx, double by) {
  return std::atan2(ax * by - ay * bx, ax * bx + ay * by);
}

// Centre of mass after every step of a run (index 0: the start), for headings.
class Track {
 public:
  void start(BodySimulation& sim, int steps) {
    path_.clear();
    path_.reserve(static_cast<std::size_t>(steps) + 1);
    path_.push_back(centre(sim));
    sim.on_step = [this](const BodySimulation& s) { path_.push_back(centre(s)); };
  }
  static void stop(BodySimulation& sim) { sim.on_step = nullptr; }
  // Direction of motion over the `window` steps ending at step `at` (clamped to the run);
  // false when the body did not move.
  bool heading(int at, int window, double& hx, double& hy) const {
    const int end = std::clamp(at, 0, static_cast<int>(path_.size()) - 1);
    const int begin = std::max(0, end - window);
    hx = path_[end].x - path_[begin].x;
    hy = path_[end].y - path_[begin].y;
    const double len = std::hypot(hx, hy);
    if (!(len > 1e-12)) return false;
    hx /= len;
    hy /= len;
    return true;
  }
  int steps() const { return static_cast<int>(path_.size()) - 1; }

 private:
  std::vector<Point> path_;
};

AssayRun food_run(Adult& a, const AssayPlacement& pl, const FoodParticle& food, const Experiment& e,
                  bool signal, Track& track) {
  const ModelParams& p = e.model;
  AssayRun run;
  a.sim->restore(a.end_of_test1);
  a.sim->food_signal = signal;
  if (!pl.clear) {
    const FoodTestResult r = unplaceable_food_test(a.sim->state(), food, p);
    run.steps = r.steps;
    run.final_distance = r.remaining;
    return run;
  }
  track.start(*a.sim, p.tests.food_steps);
  const FoodTestResult r = run_food_test(*a.sim, food, p, true);
  Track::stop(*a.sim);
  a.sim->food_signal = true;
  run.reached = r.reached;
  run.steps = r.steps;
  run.final_distance = r.remaining;
  double hx, hy;
  if (track.heading(p.tests.food_steps / 2, p.tests.heading_window, hx, hy))
    run.turning_deg =
        pl.side * angle_between(a.test1.heading_x, a.test1.heading_y, hx, hy) * kDegrees;
  return run;
}

// Particle after particle, each placed (alternately left and right, relative to the current
// heading) when the one before is reached, the body never reset; returns the particles reached.
int forage(Adult& a, const Experiment& e, const AssayParams& ap, bool signal, Track& track) {
  ModelParams p = e.model;
  const int budget = ap.forage_tests * e.model.tests.food_steps;
  a.sim->restore(a.end_of_test1);
  a.sim->food_signal = signal;
  Rng rng(derive_seed(ap.seed, {kAssayForaging}));
  double hx = a.test1.heading_x, hy = a.test1.heading_y;
  int used = 0, reached = 0;
  for (int k = 0; used < budget; ++k) {
    const double side = k % 2 == 0 ? 1.0 : -1.0;
    const FoodPlacement placed = place_food(a.sim->state(), hx, hy, side, p, rng);
    if (!placed.clear) break;
    p.tests.food_steps = budget - used;
    track.start(*a.sim, p.tests.food_steps);
    const FoodTestResult r = run_food_test(*a.sim, placed.food, p, true);
    Track::stop(*a.sim);
    used += r.steps;
    if (!r.reached) break;
    ++reached;
    double nx, ny;
    if (track.heading(track.steps(), p.tests.heading_window, nx, ny)) hx = nx, hy = ny;
  }
  a.sim->food_signal = true;
  return reached;
}

// Activation of every cell over free swimming from the end of test 1, and where each cell sits
// along and across the main axis; the simulation is restored afterwards.
ActivationTrace free_swimming_trace(Adult& a, int steps) {
  BodySimulation& sim = *a.sim;
  sim.restore(a.end_of_test1);
  ActivationTrace t;
  t.cells = sim.num_cells();
  const BodyState& s = sim.state();
  const double hx = a.test1.heading_x, hy = a.test1.heading_y;
  const double cx = s.x.mean(), cy = s.y.mean();
  std::vector<double> along(t.cells), across(t.cells);
  for (int i = 0; i < t.cells; ++i) {
    along[i] = (s.x[i] - cx) * hx + (s.y[i] - cy) * hy;
    across[i] = std::abs(-(s.x[i] - cx) * hy + (s.y[i] - cy) * hx);
  }
  const auto [lo, hi] = std::minmax_element(along.begin(), along.end());
  const double len = *hi - *lo, wide = *std::max_element(across.begin(), across.end());
  for (int i = 0; i < t.cells; ++i) {
    t.along.push_back(len > 0 ? (along[i] - *lo) / len : 0.5);
    t.across.push_back(wide > 0 ? across[i] / wide : 0.0);
  }
  t.activation.reserve(static_cast<std::size_t>(steps) * t.cells);
  for (int k = 0; k < steps && sim.step(); ++k)
    for (int i = 0; i < t.cells; ++i)
      t.activation.push_back(sim.controller().output(OutputRole::kExpansion, i) -
                             sim.controller().output(OutputRole::kContraction, i));
  sim.restore(a.end_of_test1);
  return t;
}

AssaySide side_summary(const std::vector<AssayPlacement>& pls, int side) {
  AssaySide s;
  for (const AssayPlacement& pl : pls) {
    if (pl.side != side) continue;
    ++s.placements;
    s.reach_signal += pl.signal.reached;
    s.reach_blind += pl.blind.reached;
    s.final_signal += pl.signal.final_distance;
    s.final_blind += pl.blind.final_distance;
    s.turning_signal += pl.signal.turning_deg;
    s.turning_blind += pl.blind.turning_deg;
  }
  if (s.placements > 0) {
    const double n = s.placements;
    s.reach_signal /= n, s.reach_blind /= n, s.final_signal /= n, s.final_blind /= n;
    s.turning_signal /= n, s.turning_blind /= n;
  }
  return s;
}

}  // namespace

Assay run_assay(const Genome& genome, const Experiment& e, const Components& c,
                std::uint64_t eval_seed, const AssayParams& ap) {
  const ModelParams& p = e.model;
  Assay out;
  out.evaluation = evaluate(genome, e, c, eval_seed);
  const TaskRules task = c.task(e.task, e);
  out.food_tests = std::min(task.food_tests, kNumFoodTests);
  const Evaluation& ev = out.evaluation;
  out.terms[0] = ev.displacement / p.fitness.c_m;
  for (int n = 0; n < out.food_tests; ++n)
    out.terms[1 + n] = 1.0 - ev.remaining[n] / p.fitness.c_f +
                       p.fitness.s_r * (1.0 - ev.food_steps[n] / p.fitness.t_max);
  if (!ev.viable) {
    out.verdict = "not viable: " + ev.reason;
    return out;
  }
  Adult first = grow_adult(genome, e, c);
  const BodyState& s = first.end_of_test1.state;
  out.body_length = body_length(s, p.physics.cell_radius);
  out.swims = ev.displacement >= out.body_length;
  out.behaviour = classify_behaviour(free_swimming_trace(first, ap.behaviour_steps));
  // The held-out placements, drawn in order from the assay's own stream.
  Rng rng(derive_seed(ap.seed, {kAssayPlacements}));
  std::vector<FoodParticle> foods;
  const double cx = s.x.mean(), cy = s.y.mean();
  for (int k = 0; k < ap.placements; ++k) {
    AssayPlacement pl;
    pl.side = k % 2 == 0 ? 1 : -1;
    const FoodPlacement placed =
        place_food(s, first.test1.heading_x, first.test1.heading_y, pl.side, p, rng);
    pl.clear = placed.clear;
    pl.distance = std::hypot(placed.food.x - cx, placed.food.y - cy);
    pl.angle_deg = pl.side *
                   angle_between(first.test1.heading_x, first.test1.heading_y, placed.food.x - cx,
                                 placed.food.y - cy) *
                   kDegrees;
    out.placements.push_back(pl);
    foods.push_back(placed.food);
  }
  // Runs 0 .. 2N-1: placement k/2 with the signal (even) or blind (odd); then the two
  // foraging runs. Each thread simulates its own copy of the same adult body.
  const int runs = 2 * ap.placements + 2;
  std::vector<AssayRun> results(2 * ap.placements);
  std::array<int, 2> foraged{};
#pragma omp parallel
  {
    Adult own = omp_get_thread_num() == 0 ? std::move(first) : grow_adult(genome, e, c);
    Track track;
#pragma omp for schedule(dynamic)
    for (int r = 0; r < runs; ++r) {
      if (r < 2 * ap.placements)
        results[r] = food_run(own, out.placements[r / 2], foods[r / 2], e, r % 2 == 0, track);
      else
        foraged[r - 2 * ap.placements] = forage(own, e, ap, r % 2 == 0, track);
    }
  }
  for (int k = 0; k < ap.placements; ++k) {
    out.placements[k].signal = results[2 * k];
    out.placements[k].blind = results[2 * k + 1];
  }
  out.forage_signal = foraged[0];
  out.forage_blind = foraged[1];
  out.forage_steps = ap.forage_tests * p.tests.food_steps;
  out.sides = {side_summary(out.placements, 1), side_summary(out.placements, -1)};
  out.chemotactic = std::ranges::all_of(out.sides, [&](const AssaySide& side) {
    return side.placements > 0 && side.reach_signal >= ap.min_reach &&
           side.reach_signal - side.reach_blind >= ap.min_advantage;
  });
  out.verdict = fmt::format("{}, {}", out.swims ? "swims" : "does not swim",
                            out.chemotactic ? "chemotactic" : "not chemotactic");
  return out;
}

std::string assay_verdict_line(const Assay& a) {
  if (a.placements.empty()) return "verdict: " + a.verdict;
  return fmt::format(
      "verdict: {} (reached with the signal: left {:.2f}, right {:.2f}; blind: left {:.2f}, "
      "right {:.2f})",
      a.verdict, a.sides[0].reach_signal, a.sides[1].reach_signal, a.sides[0].reach_blind,
      a.sides[1].reach_blind);
}

std::string assay_report(const Assay& a, const AssayParams& p) {
  const Evaluation& ev = a.evaluation;
  std::string out =
      fmt::format("score card: {}\n", ev.viable ? fmt::format("fitness {:.6g}", ev.fitness)
                                                : "not viable: " + ev.reason);
  out += fmt::format("  test 1: d = {:.4g} u, d / c_m = {:.4g}\n", ev.displacement, a.terms[0]);
  for (int n = 0; n < a.food_tests; ++n)
    out += fmt::format("  test {} ({}): d_n = {:.4g} u, t_n = {}, term = {:.4g}\n", n + 2,
                       n < 2 ? "left" : "right", ev.remaining[n], ev.food_steps[n], a.terms[1 + n]);
  if (a.placements.empty()) return out + assay_verdict_line(a) + "\n";
  out += fmt::format("body: {} cells, {:.4g} u long; swims if d >= its length\n", ev.cells,
                     a.body_length);
  out +=
      fmt::format("behaviour: {}{} (synchrony {:.2f}, mean activation rising {:.2f} of the time)\n",
                  a.behaviour.name, a.behaviour.detail.empty() ? "" : ", " + a.behaviour.detail,
                  a.behaviour.synchrony, a.behaviour.rise_fraction);
  int unclear = 0;
  for (const AssayPlacement& pl : a.placements) unclear += !pl.clear;
  out += fmt::format(
      "held-out placements: {} (seed {}), each with the signal and blind{}\n"
      "  side   n   reached signal/blind   final distance signal/blind (u)   turning "
      "signal/blind (deg)\n",
      a.placements.size(), p.seed,
      unclear ? fmt::format(", {} touching the body in every draw", unclear) : "");
  const char* names[] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const AssaySide& s = a.sides[k];
    out += fmt::format(
        "  {:<5} {:>3}   {:>6.2f} / {:<6.2f}         {:>8.1f} / {:<8.1f}"
        "               {:>6.1f} / {:<6.1f}\n",
        names[k], s.placements, s.reach_signal, s.reach_blind, s.final_signal, s.final_blind,
        s.turning_signal, s.turning_blind);
  }
  out += fmt::format(
      "foraging ({} steps, the body never reset): {} particles with the signal, {} "
      "blind\n",
      a.forage_steps, a.forage_signal, a.forage_blind);
  return out + assay_verdict_line(a) + "\n";
}

std::string assay_csv(const Assay& a) {
  std::string out =
      "placement,side,angle_deg,distance,clear,signal_reached,signal_steps,signal_final_distance,"
      "signal_turning_deg,blind_reached,blind_steps,blind_final_distance,blind_turning_deg\n";
  for (std::size_t k = 0; k < a.placements.size(); ++k) {
    const AssayPlacement& pl = a.placements[k];
    out += fmt::format("{},{},{:.6g},{:.6g},{},{},{},{:.6g},{:.6g},{},{},{:.6g},{:.6g}\n", k,
                       pl.side > 0 ? "left" : "right", pl.angle_deg, pl.distance, pl.clear ? 1 : 0,
                       pl.signal.reached ? 1 : 0, pl.signal.steps, pl.signal.final_distance,
                       pl.signal.turning_deg, pl.blind.reached ? 1 : 0, pl.blind.steps,
                       pl.blind.final_distance, pl.blind.turning_deg);
  }
  return out;
}

}  // namespace animat
