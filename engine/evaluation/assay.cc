#include "engine/evaluation/assay.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include <fmt/format.h>

#include "base/first_error.h"
#include "base/rng.h"
#include "engine/evaluation/evaluation_food.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/evaluation/fitness.h"
#include "engine/model/ordered_sum.h"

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
  return {ordered_mean(sim.state().x), ordered_mean(sim.state().y)};
}

// The adult body at the end of test 1, as the evaluation simulates it.
// Steps over which the turn takes a body's direction of motion: ten main-axis windows, many
// strokes of a pulsating body but short against a food test.
int turn_window(const ModelParams& p) {
  return 10 * p.tests.heading_window;
}

struct Adult {
  std::unique_ptr<BodySimulation> sim;
  BodyShape shape;  // as grown (at maturation)
  LocomotionResult test1;
  SimulationSnapshot end_of_test1;
  // Where the body was going at the end of test 1, for the turn: the motion over its last
  // turn_window steps (the main axis's few steps can catch a stroke's recoil), else test 1's
  // main axis.
  Point going{1.0, 0.0};
};

// perturbation.redraw draws the damage from eval_seed too, as the score card's evaluation does.
Adult grow_adult(const Genome& genome, const Experiment& e, const Components& c,
                 std::uint64_t eval_seed) {
  Adult a;
  a.sim = std::make_unique<BodySimulation>(e.model, c.backend(e.backend, e),
                                           c.controller(e.scene.controller, e, genome));
  grow_body(*a.sim, e);
  a.shape = body_shape(a.sim->state(), a.sim->scene().num_chambers());
  const int steps = e.model.tests.locomotion_steps;
  const int from = steps - std::min(steps, turn_window(e.model));
  Point start = centre(*a.sim);
  int step = 0;
  a.sim->on_step = [&](const BodySimulation& s) {
    if (++step == from) start = centre(s);
  };
  a.test1 = run_locomotion_test(*a.sim, e.model);
  a.sim->on_step = nullptr;
  a.sim->perturb(e.model.perturbation, eval_seed);  // as the evaluation's food tests have it
  a.end_of_test1 = a.sim->snapshot();
  const Point end = centre(*a.sim);
  a.going = {a.test1.heading_x, a.test1.heading_y};
  if (std::hypot(end.x - start.x, end.y - start.y) >= 0.1 * e.model.physics.cell_radius)
    a.going = {end.x - start.x, end.y - start.y};
  return a;
}

// Largest extent of the body along its principal axis, cells whole.
double body_length(const StateView& s, double cell_radius) {
  const auto [ax, ay] = principal_axis(s);
  const Eigen::ArrayXd along = s.x * ax + s.y * ay;
  return along.maxCoeff() - along.minCoeff() + 2.0 * cell_radius;
}

// The body's heading: its direction of motion (mx, my), the paper's main axis (a body may swim
// sideways to its long axis, and a roundish body's principal axis says nothing); the principal
// axis only for a body that did not move.
Point heading_of(const StateView& s, double mx, double my) {
  const double len = std::hypot(mx, my);
  if (len > 0) return {mx / len, my / len};
  const auto [ax, ay] = principal_axis(s);
  return {ax, ay};
}

// Unsigned angle (degrees, 0-180) between the heading and the bearing from the centre of mass
// to the food.
double off_bearing_deg(const StateView& s, Point heading, const FoodParticle& food) {
  const double bx = food.x - ordered_mean(s.x), by = food.y - ordered_mean(s.y);
  return std::abs(std::atan2(heading.x * by - heading.y * bx, heading.x * bx + heading.y * by)) *
         kDegrees;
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
    const Point d = motion(at, window);
    hx = d.x;
    hy = d.y;
    const double len = std::hypot(hx, hy);
    if (!(len > 1e-12)) return false;
    hx /= len;
    hy /= len;
    return true;
  }
  int steps() const { return static_cast<int>(path_.size()) - 1; }
  // Displacement over the `window` steps ending at step `at` (clamped to the run).
  Point motion(int at, int window) const {
    const int end = std::clamp(at, 0, steps());
    const int begin = std::max(0, end - window);
    return {path_[end].x - path_[begin].x, path_[end].y - path_[begin].y};
  }
  double length() const {
    double sum = 0.0;
    for (std::size_t k = 1; k < path_.size(); ++k)
      sum += std::hypot(path_[k].x - path_[k - 1].x, path_[k].y - path_[k - 1].y);
    return sum;
  }
  const std::vector<Point>& points() const { return path_; }
  double travel() const {
    return std::hypot(path_.back().x - path_.front().x, path_.back().y - path_.front().y);
  }

 private:
  std::vector<Point> path_;
};

AssayRun food_run(Adult& a, const AssayPlacement& pl, const FoodParticle& food, const Experiment& e,
                  bool signal, bool keep_path, Track& track) {
  const ModelParams& p = e.model;
  AssayRun run;
  a.sim->restore(a.end_of_test1);
  a.sim->food_signal = signal;
  const double initial = centre_of_mass_distance(a.sim->state(), food);
  if (!pl.clear) {
    const FoodTestResult r = unplaceable_food_test(a.sim->state(), food, p);
    run.steps = r.steps;
    run.final_distance = r.remaining;
    return run;
  }
  const double off_before =
      off_bearing_deg(a.sim->state(), heading_of(a.sim->state(), a.going.x, a.going.y), food);
  track.start(*a.sim, p.tests.food_steps);
  const FoodTestResult r = run_food_test(*a.sim, food, p, true);
  Track::stop(*a.sim);
  a.sim->food_signal = true;
  run.reached = r.reached;
  run.steps = r.steps;
  // Measured to where the particle is at the end: it may move (perturbation.food_speed).
  run.final_distance = centre_of_mass_distance(a.sim->state(), r.food);
  run.closed = initial > 0 ? (initial - run.final_distance) / initial : 0.0;
  run.path = track.length();
  run.travel = track.travel();
  // The final heading follows the motion over the run's last turn_window steps; a body that
  // hardly moved (less than a tenth of a cell radius) keeps the side of its axis that was ahead.
  const Point start_axis = heading_of(a.end_of_test1.state, a.going.x, a.going.y);
  Point motion = track.motion(track.steps(), turn_window(p));
  if (std::hypot(motion.x, motion.y) < 0.1 * p.physics.cell_radius) motion = start_axis;
  run.turn_deg =
      off_before -
      off_bearing_deg(a.sim->state(), heading_of(a.sim->state(), motion.x, motion.y), r.food);
  if (keep_path) {
    for (const Point& q : track.points()) run.path_points.push_back({q.x, q.y});
    const StateView s = a.sim->state();
    run.end_x.assign(s.x.begin(), s.x.end());
    run.end_y.assign(s.y.begin(), s.y.end());
  }
  return run;
}

// Particle after particle, each placed (alternately left and right, relative to the current
// heading) when the one before is reached, the body never reset; returns the particles reached.
int forage(Adult& a, const Experiment& e, const ModelParams& placing, const AssayParams& ap,
           bool signal, Track& track) {
  ModelParams p = placing;
  const int budget = ap.forage_tests * e.model.tests.food_steps;
  a.sim->restore(a.end_of_test1);
  a.sim->food_signal = signal;
  Rng rng(derive_seed(ap.seed, {kAssayForaging}));
  double hx = a.test1.heading_x, hy = a.test1.heading_y;
  int used = 0, reached = 0;
  for (int k = 0; used < budget; ++k) {
    if (ap.checkpoint && omp_get_thread_num() == 0) ap.checkpoint();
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
  const StateView s = sim.state();
  const double hx = a.test1.heading_x, hy = a.test1.heading_y;
  const double cx = ordered_mean(s.x), cy = ordered_mean(s.y);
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

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::ranges::sort(v);
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

AssaySide side_summary(const std::vector<AssayPlacement>& pls, int side) {
  AssaySide s;
  std::vector<double> travel;
  for (const AssayPlacement& pl : pls) {
    if (pl.side != side) continue;
    ++s.placements;
    s.reach_signal += pl.signal.reached;
    s.reach_blind += pl.blind.reached;
    s.final_signal += pl.signal.final_distance;
    s.final_blind += pl.blind.final_distance;
    s.closed_signal += pl.signal.closed;
    s.closed_blind += pl.blind.closed;
    s.path_signal += pl.signal.path;
    s.path_blind += pl.blind.path;
    s.turn_signal += pl.signal.turn_deg;
    s.turn_blind += pl.blind.turn_deg;
    if (pl.signal.reached) travel.push_back(pl.signal.travel);
  }
  if (s.placements > 0) {
    const double n = s.placements;
    for (double* v :
         {&s.reach_signal, &s.reach_blind, &s.final_signal, &s.final_blind, &s.closed_signal,
          &s.closed_blind, &s.path_signal, &s.path_blind, &s.turn_signal, &s.turn_blind})
      *v /= n;
  }
  s.travel_reached = median(std::move(travel));
  return s;
}

// The model as the assay places food: the paper's geometry in body lengths, or the experiment's.
ModelParams placing_params(const ModelParams& model, const AssayParams& ap, double body_length) {
  ModelParams p = model;
  if (ap.experiment_geometry) return p;
  p.tests.food_distance_min = ap.min_lengths * body_length;
  p.tests.food_distance_max = ap.max_lengths * body_length;
  p.tests.food_angle_min_deg = ap.angle_min_deg;
  p.tests.food_angle_max_deg = ap.angle_max_deg;
  return p;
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
  out.terms[0] = locomotion_term(ev.displacement, p.fitness, out.food_tests);
  for (int n = 0; n < out.food_tests; ++n) out.terms[1 + n] = food_term(ev, p.fitness, n);
  if (!ev.viable) {
    out.verdict = "not viable: " + ev.reason;
    return out;
  }
  Adult first = grow_adult(genome, e, c, eval_seed);
  const StateView s = first.end_of_test1.state;
  out.body_length = body_length(s, p.physics.cell_radius);
  out.shape = first.shape;
  out.swims = ev.displacement >= out.body_length;
  out.behaviour = classify_behaviour(free_swimming_trace(first, ap.behaviour_steps));
  if (out.food_tests == 0) {  // a locomotion task: whether it swims is the whole verdict
    out.verdict =
        fmt::format("{} (the task has no food tests)", out.swims ? "swims" : "does not swim");
    return out;
  }
  const ModelParams placing = placing_params(p, ap, out.body_length);
  out.distance_min = placing.tests.food_distance_min;
  out.distance_max = placing.tests.food_distance_max;
  out.angle_min_deg = placing.tests.food_angle_min_deg;
  out.angle_max_deg = placing.tests.food_angle_max_deg;
  out.food_range = p.food.range;
  out.food_radius = p.tests.food_radius;
  out.cell_radius = p.physics.cell_radius;
  out.start_x.assign(s.x.begin(), s.x.end());
  out.start_y.assign(s.y.begin(), s.y.end());
  const Point axis = heading_of(s, first.going.x, first.going.y);
  out.start_heading = {axis.x, axis.y};
  // The held-out placements, drawn in order from the assay's own stream.
  Rng rng(derive_seed(ap.seed, {kAssayPlacements}));
  std::vector<FoodParticle> foods;
  const double cx = ordered_mean(s.x), cy = ordered_mean(s.y);
  for (int k = 0; k < ap.placements; ++k) {
    AssayPlacement pl;
    pl.side = k % 2 == 0 ? 1 : -1;
    const FoodPlacement placed =
        place_food(s, first.test1.heading_x, first.test1.heading_y, pl.side, placing, rng);
    pl.clear = placed.clear;
    pl.distance = std::hypot(placed.food.x - cx, placed.food.y - cy);
    pl.angle_deg = pl.side *
                   angle_between(first.test1.heading_x, first.test1.heading_y, placed.food.x - cx,
                                 placed.food.y - cy) *
                   kDegrees;
    out.placements.push_back(pl);
    foods.push_back(placed.food);
    out.foods.push_back({placed.food.x, placed.food.y});
  }
  // Runs 0 .. 2N-1: placement k/2 with the signal (even) or blind (odd); then the two
  // foraging runs. Each thread simulates its own copy of the same adult body.
  const int runs = 2 * ap.placements + 2;
  std::vector<AssayRun> results(2 * ap.placements);
  std::array<int, 2> foraged{};
  // A thread whose adult could not grow runs none of the loop: error has failed by then.
  FirstError error;
#pragma omp parallel
  {
    Adult own;
    error.run([&] {
      own = omp_get_thread_num() == 0 ? std::move(first) : grow_adult(genome, e, c, eval_seed);
    });
    Track track;
#pragma omp for schedule(dynamic)
    for (int r = 0; r < runs; ++r) {
      error.run([&] {
        if (ap.checkpoint && omp_get_thread_num() == 0) ap.checkpoint();
        if (r < 2 * ap.placements)
          results[r] = food_run(own, out.placements[r / 2], foods[r / 2], e, r % 2 == 0,
                                r / 2 < ap.kept_paths, track);
        else
          foraged[r - 2 * ap.placements] = forage(own, e, placing, ap, r % 2 == 0, track);
      });
    }
  }
  error.rethrow();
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
           side.reach_signal - side.reach_blind >= ap.min_advantage &&
           side.travel_reached >= ap.min_travel * out.body_length;
  });
  out.verdict = fmt::format("{}, {}", out.swims ? "swims" : "does not swim",
                            out.chemotactic ? "chemotactic" : "not chemotactic");
  return out;
}

std::string assay_verdict_line(const Assay& a) {
  if (a.placements.empty()) return "verdict: " + a.verdict;
  return fmt::format(
      "verdict: {} (reached with the signal: left {:.2f}, right {:.2f}; blind: left {:.2f}, "
      "right {:.2f}; median travel to the food {:.2f} / {:.2f} body lengths)",
      a.verdict, a.sides[0].reach_signal, a.sides[1].reach_signal, a.sides[0].reach_blind,
      a.sides[1].reach_blind, a.sides[0].travel_reached / a.body_length,
      a.sides[1].travel_reached / a.body_length);
}

std::string assay_report(const Assay& a, const AssayParams& p) {
  const Evaluation& ev = a.evaluation;
  std::string out =
      fmt::format("score card: {}\n", ev.viable ? fmt::format("fitness {:.6g}", ev.fitness)
                                                : "not viable: " + ev.reason);
  out += fmt::format("  test 1: d = {:.4g} u, first term = {:.4g}\n", ev.displacement, a.terms[0]);
  for (int n = 0; n < a.food_tests; ++n)
    out += fmt::format("  test {} ({}): d_n = {:.4g} u, t_n = {}, term = {:.4g}\n", n + 2,
                       n < 2 ? "left" : "right", ev.remaining[n], ev.food_steps[n], a.terms[1 + n]);
  if (!ev.viable) return out + assay_verdict_line(a) + "\n";
  out += fmt::format("body: {} cells, {:.4g} u long; swims if d >= its length\n", ev.cells,
                     a.body_length);
  out += "shape: " + shape_line(a.shape) + "\n";
  out +=
      fmt::format("behaviour: {}{} (synchrony {:.2f}, mean activation rising {:.2f} of the time)\n",
                  a.behaviour.name, a.behaviour.detail.empty() ? "" : ", " + a.behaviour.detail,
                  a.behaviour.synchrony, a.behaviour.rise_fraction);
  if (a.placements.empty()) return out + assay_verdict_line(a) + "\n";
  int unclear = 0;
  for (const AssayPlacement& pl : a.placements) unclear += !pl.clear;
  out += fmt::format(
      "held-out placements: {} (seed {}) at {:.4g}-{:.4g} u ({}), {:.4g}-{:.4g} degrees off the "
      "main axis, each with the signal and blind{}\n",
      a.placements.size(), p.seed, a.distance_min, a.distance_max,
      p.experiment_geometry
          ? "the experiment's tests.food_distance_*"
          : fmt::format("{:.4g}-{:.4g} body lengths", p.min_lengths, p.max_lengths),
      a.angle_min_deg, a.angle_max_deg,
      unclear ? fmt::format(", {} touching the body in every draw", unclear) : "");
  if (a.distance_max > a.food_range)
    out += fmt::format(
        "  note: food.range is {:.4g} u: the signal does not reach a body {:.4g} u away\n",
        a.food_range, a.distance_max);
  out += fmt::format(
      "  side   n   reached   final distance (u)   closed       path (u)        turn (deg)"
      "     travel reached (u)\n"
      "             sig/blind sig / blind          sig / blind  sig / blind     sig / blind\n");
  const char* names[] = {"left", "right"};
  for (int k = 0; k < 2; ++k) {
    const AssaySide& s = a.sides[k];
    out += fmt::format(
        "  {:<5} {:>3}   {:.2f}/{:.2f} {:>6.1f} / {:<6.1f}      {:>5.2f} / {:<5.2f} {:>6.0f} / "
        "{:<6.0f} "
        "{:>6.1f} / {:<6.1f} {:>8.1f}\n",
        names[k], s.placements, s.reach_signal, s.reach_blind, s.final_signal, s.final_blind,
        s.closed_signal, s.closed_blind, s.path_signal, s.path_blind, s.turn_signal, s.turn_blind,
        s.travel_reached);
  }
  out += fmt::format(
      "foraging ({} steps, the body never reset): {} particles with the signal, {} "
      "blind\n",
      a.forage_steps, a.forage_signal, a.forage_blind);
  return out + assay_verdict_line(a) + "\n";
}

std::string assay_csv(const Assay& a) {
  std::string out = "placement,side,angle_deg,distance,distance_body_lengths,clear";
  for (const char* run : {"signal", "blind"})
    out += fmt::format(
        ",{0}_reached,{0}_steps,{0}_final_distance,{0}_closed,{0}_path,{0}_travel,"
        "{0}_turn_deg",
        run);
  out += "\n";
  for (std::size_t k = 0; k < a.placements.size(); ++k) {
    const AssayPlacement& pl = a.placements[k];
    out += fmt::format("{},{},{:.17g},{:.17g},{:.17g},{}", k, pl.side > 0 ? "left" : "right",
                       pl.angle_deg, pl.distance, pl.distance / a.body_length, pl.clear ? 1 : 0);
    for (const AssayRun* r : {&pl.signal, &pl.blind})
      out += fmt::format(",{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}", r->reached ? 1 : 0,
                         r->steps, r->final_distance, r->closed, r->path, r->travel, r->turn_deg);
    out += "\n";
  }
  return out;
}

}  // namespace animat
