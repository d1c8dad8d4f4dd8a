#include "engine/studies/precision_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "base/first_error.h"
#include "base/progress.h"
#include "base/rng.h"
#include "base/statistics.h"
#include "engine/body/body_shapes.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/model/ordered_sum.h"
#include "engine/view/svg_chart.h"
#include "genome/genome_random.h"

namespace animat {
namespace {

const char* integrator_name(Integrator i) {
  switch (i) {
    case Integrator::kSemiImplicitEuler:
      return "semi_implicit_euler";
    case Integrator::kVelocityVerlet:
      return "velocity_verlet";
    case Integrator::kRk4:
      return "rk4";
  }
  return "?";
}

struct Run {
  BodyState state;
  double cost_us = 0.0;
  bool unstable = false;
};

Run run_once(const Experiment& scene, const PrecisionMethod& m, int steps, const Components& c,
             double nudge = 0.0) {
  Experiment x = scene;
  x.model.physics.integrator = m.integrator;
  x.model.physics.substeps = m.substeps;
  x.model.physics.box2d.substeps = m.substeps;
  x.model.physics.box2d.velocity_iterations = m.velocity_iterations;
  x.model.physics.box2d.position_iterations = m.position_iterations;
  BodySimulation sim = start_scene(x, m.backend, c);
  if (nudge != 0.0) {
    SimulationSnapshot s = sim.snapshot();
    for (int i = 0; i < s.state.num_cells(); ++i) s.state.x[i] += nudge * std::cos(2.4 * i);
    sim.restore(s);
  }
  Run r;
  const auto begin = std::chrono::steady_clock::now();
  for (int s = 0; s < steps && !r.unstable; ++s) r.unstable = !advance_scene(sim, x.model);
  r.cost_us =
      std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - begin).count() /
      steps;
  r.state = sim.state().copy();
  return r;
}

double relative_rms(const StateView& a, const BodyState& ref) {
  return std::sqrt(ordered_mean(((a.x - ref.x).square() + (a.y - ref.y).square()))) /
         body_diameter(ref);
}

}  // namespace

std::string PrecisionMethod::label() const {
  return fmt::format("{}/{}", curve(), substeps);
}

std::string PrecisionMethod::curve() const {
  if (backend == "box2d")
    return fmt::format("box2d/{}x{}", velocity_iterations, position_iterations);
  return fmt::format("{}/{}", backend, integrator_name(integrator));
}

std::vector<PrecisionMethod> default_precision_methods(bool quick) {
  std::vector<PrecisionMethod> m;
  const auto add = [&](const std::string& b, Integrator i, std::vector<int> subs,
                       int vi = Box2dParams{}.velocity_iterations,
                       int pi = Box2dParams{}.position_iterations) {
    for (int s : subs) m.push_back({b, i, s, vi, pi});
  };
  if (quick) {
    add("native", Integrator::kSemiImplicitEuler, {2, 4});
    add("native", Integrator::kRk4, {8});
    add("box2d", Integrator::kSemiImplicitEuler, {16});
    return m;
  }
  add("native", Integrator::kSemiImplicitEuler, {1, 2, 4, 8, 16, 32, 64, 128});
  add("native", Integrator::kVelocityVerlet, {4, 8, 16, 32, 64, 128});
  add("native", Integrator::kRk4, {2, 4, 8, 16, 32, 64});
  add("box2d", Integrator::kSemiImplicitEuler, {4, 8, 16, 32, 64, 128});  // default iterations
  add("box2d", Integrator::kSemiImplicitEuler, {16, 64}, 1, 1);
  add("box2d", Integrator::kSemiImplicitEuler, {16, 64}, 8, 3);
  return m;
}

PrecisionStudy run_precision_study(const Experiment& scene, const PrecisionParams& p,
                                   const Components& c) {
  PrecisionStudy s;
  s.horizon = p.horizon;
  s.reference_substeps = p.reference_substeps;
  const PrecisionMethod ref{"native", Integrator::kRk4, p.reference_substeps};
  const Run reference = run_once(scene, ref, p.horizon, c);
  PrecisionMethod half = ref;
  half.substeps /= 2;
  s.reference_error = relative_rms(run_once(scene, half, p.horizon, c).state, reference.state);
  // Where the scene starts to amplify a 1e-6 u nudge (default method against itself).
  const PrecisionMethod def{"native", Integrator::kSemiImplicitEuler, 4};
  for (int h : {25, 50, 100, 200, 400, 800, 1600}) {
    const double grown =
        relative_rms(run_once(scene, def, h, c, 1e-6).state, run_once(scene, def, h, c).state);
    if (grown > 1e-6) {
      s.divergence_horizon = h;
      break;
    }
  }
  const std::vector<PrecisionMethod> methods =
      p.methods.empty() ? default_precision_methods(false) : p.methods;
  Progress done("bench precision: methods", static_cast<long long>(methods.size()), "measured");
  for (const PrecisionMethod& m : methods) {
    std::vector<double> costs;
    PrecisionPoint pt{m, 0.0, 0.0, false};
    for (int k = 0; k < std::max(1, p.repeats); ++k) {
      const Run r = run_once(scene, m, p.horizon, c);
      costs.push_back(r.cost_us);
      if (k == 0) {
        pt.unstable = r.unstable;
        pt.error = r.unstable ? std::numeric_limits<double>::infinity()
                              : relative_rms(r.state, reference.state);
      }
    }
    std::sort(costs.begin(), costs.end());
    pt.cost_us = costs[costs.size() / 2];
    s.points.push_back(pt);
    done.add();
  }
  return s;
}

std::string precision_csv(const PrecisionStudy& s) {
  std::string out =
      "method,backend,integrator,substeps,velocity_iterations,position_iterations,"
      "cost_us_per_step,error,unstable\n";
  for (const PrecisionPoint& p : s.points)
    out += fmt::format("{},{},{},{},{},{},{:.17g},{:.17g},{}\n", p.method.curve(), p.method.backend,
                       p.method.backend == "box2d" ? "box2d" : integrator_name(p.method.integrator),
                       p.method.substeps, p.method.velocity_iterations,
                       p.method.position_iterations, p.cost_us, p.error, p.unstable ? 1 : 0);
  return out;
}

std::string precision_svg(const PrecisionStudy& s, const std::string& title) {
  Chart chart;
  chart.title = title;
  chart.x = {"cost (µs per simulated step)", true};
  chart.y = {fmt::format("RMS position error / body length at {} steps", s.horizon), true};
  for (const PrecisionPoint& p : s.points) {
    const auto same = [&](const ChartSeries& c) { return c.name == p.method.curve(); };
    auto it = std::find_if(chart.series.begin(), chart.series.end(), same);
    if (it == chart.series.end()) {
      chart.series.push_back({.name = p.method.curve(), .markers = true});
      it = chart.series.end() - 1;
    }
    // An unstable run has no error to show; its curve goes on through the others.
    if (p.unstable || !(p.error > 0)) continue;
    it->points.push_back(
        {p.cost_us, p.error,
         fmt::format("{}: {:.3g} µs, {:.3g}", p.method.label(), p.cost_us, p.error)});
  }
  return chart_svg(chart);
}

std::string precision_summary(const PrecisionStudy& s) {
  std::string out = fmt::format(
      "horizon {} steps (a 1e-6 u nudge grows past 1e-6 of the body length by {} steps); "
      "reference native/rk4/{}, its error at half the sub-steps {:.2e}\n",
      s.horizon, s.divergence_horizon > 0 ? std::to_string(s.divergence_horizon) : "> 1600",
      s.reference_substeps, s.reference_error);
  out += fmt::format("{:<28} {:>12} {:>12}\n", "method", "cost_us", "error");
  for (const PrecisionPoint& p : s.points)
    out += fmt::format("{:<28} {:>12.3g} {:>12}\n", p.method.label(), p.cost_us,
                       p.unstable ? "unstable" : fmt::format("{:.3g}", p.error));
  out += "\ncheapest method reaching each error level (Pareto front):\n";
  for (double level : {1e-1, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    const PrecisionPoint* best = nullptr;
    const PrecisionPoint* best_native = nullptr;
    const PrecisionPoint* best_box2d = nullptr;
    for (const PrecisionPoint& p : s.points) {
      if (p.unstable || p.error > level) continue;
      if (!best || p.cost_us < best->cost_us) best = &p;
      const PrecisionPoint*& b = p.method.backend == "box2d" ? best_box2d : best_native;
      if (!b || p.cost_us < b->cost_us) b = &p;
    }
    out += fmt::format(
        "  error <= {:.0e}: {:<24} native/box2d cost {}\n", level,
        best ? fmt::format("{} ({:.3g} µs)", best->method.label(), best->cost_us) : "none",
        best_native && best_box2d
            ? fmt::format("{:.3f}", best_native->cost_us / best_box2d->cost_us)
            : "- (one backend never reaches it)");
  }
  return out;
}

}  // namespace animat

namespace animat {
namespace {

Experiment with_method(Experiment x, const PrecisionMethod& m) {
  x.backend = m.backend;
  x.task = "locomotion";
  x.model.physics.integrator = m.integrator;
  x.model.physics.substeps = m.substeps;
  x.model.physics.box2d.substeps = m.substeps;
  x.model.physics.box2d.velocity_iterations = m.velocity_iterations;
  x.model.physics.box2d.position_iterations = m.position_iterations;
  return x;
}

Genome genome_at(const Experiment& e, int index) {
  return random_genome_at(RandomGenomeParams{}, static_cast<std::uint64_t>(e.crossval.genomes_seed),
                          static_cast<std::uint64_t>(index));
}

std::vector<double> displacements(const Experiment& e, const std::vector<int>& index,
                                  const PrecisionMethod& m, const Components& c, double& seconds) {
  std::vector<double> d(index.size());
  const Experiment x = with_method(e, m);
  Progress done(fmt::format("bench precision: the genomes with {}", m.label()),
                static_cast<long long>(index.size()), "genomes");
  const auto begin = std::chrono::steady_clock::now();
  FirstError error;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t k = 0; k < index.size(); ++k)
    error.run([&] {
      d[k] = evaluate(genome_at(e, index[k]), x, c, 0).displacement;
      done.add();
    });
  error.rethrow();
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  return d;
}

}  // namespace

GenomePrecision run_genome_precision(const Experiment& e, int count,
                                     const std::vector<PrecisionMethod>& methods,
                                     const PrecisionMethod& reference, const Components& c) {
  GenomePrecision g;
  g.reference = reference;
  // Viable genomes found with the default native method (cheap), in index order.
  const Experiment screen = with_method(e, {"native", Integrator::kSemiImplicitEuler, 4});
  std::vector<int> index;
  constexpr int kChunk = 32;
  std::optional<Progress> found;
  found.emplace("bench precision: viable random genomes", count, "found");
  while (static_cast<int>(index.size()) < count) {
    std::vector<char> ok(kChunk, 0);
    const int first = g.drawn;
    FirstError error;
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < kChunk; ++k)
      error.run([&] { ok[k] = evaluate(genome_at(e, first + k), screen, c, 0).viable; });
    error.rethrow();
    for (int k = 0; k < kChunk && static_cast<int>(index.size()) < count; ++k, ++g.drawn)
      if (ok[k]) {
        index.push_back(first + k);
        found->add();
      }
  }
  found.reset();
  g.genomes = count;
  double seconds = 0.0;
  const std::vector<double> ref = displacements(e, index, reference, c, seconds);
  g.reference_mean = mean(ref);
  for (const PrecisionMethod& m : methods) {
    GenomePrecisionRow r;
    r.method = m;
    const std::vector<double> d = displacements(e, index, m, c, r.seconds);
    r.mean_displacement = mean(d);
    double err = 0.0;
    for (std::size_t k = 0; k < d.size(); ++k) err += std::abs(d[k] - ref[k]);
    r.mean_abs_error = err / d.size() / g.reference_mean;
    r.spearman = spearman(ref, d);
    g.rows.push_back(r);
  }
  return g;
}

std::string genome_precision_report(const GenomePrecision& g) {
  std::string out = fmt::format(
      "test-1 displacement of {} viable random genomes ({} drawn); reference {}: mean {:.3f} u\n",
      g.genomes, g.drawn, g.reference.label(), g.reference_mean);
  out += fmt::format("{:<28} {:>10} {:>16} {:>10} {:>9}\n", "method", "mean_u", "mean|err|/mean",
                     "spearman", "seconds");
  for (const GenomePrecisionRow& r : g.rows)
    out += fmt::format("{:<28} {:>10.3f} {:>16.3g} {:>10.3f} {:>9.1f}\n", r.method.label(),
                       r.mean_displacement, r.mean_abs_error, r.spearman, r.seconds);
  return out;
}

}  // namespace animat
