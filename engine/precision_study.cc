#include "engine/precision_study.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>

#include <fmt/format.h>

#include "engine/body_shapes.h"
#include "engine/evaluator.h"
#include "engine/experiment_scene.h"
#include "engine/statistics.h"
#include "genome/genome_random.h"
#include "genome/rng.h"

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
  r.state = sim.state();
  return r;
}

double relative_rms(const BodyState& a, const BodyState& ref) {
  return std::sqrt(((a.x - ref.x).square() + (a.y - ref.y).square()).mean()) / body_diameter(ref);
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
  const auto add = [&](const std::string& b, Integrator i, std::vector<int> subs, int vi = 8,
                       int pi = 3) {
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
  add("box2d", Integrator::kSemiImplicitEuler, {4, 8, 16, 32, 64, 128});
  add("box2d", Integrator::kSemiImplicitEuler, {4, 16, 64}, 1, 1);
  return m;
}

PrecisionStudy run_precision_study(const Experiment& scene, const PrecisionParams& p,
                                   const Components& c) {
  PrecisionStudy s;
  s.horizon = p.horizon;
  s.reference_substeps = p.reference_substeps;
  const PrecisionMethod ref{"native", Integrator::kRk4, p.reference_substeps, 8, 3};
  const Run reference = run_once(scene, ref, p.horizon, c);
  PrecisionMethod half = ref;
  half.substeps /= 2;
  s.reference_error = relative_rms(run_once(scene, half, p.horizon, c).state, reference.state);
  // Where the scene starts to amplify a 1e-6 u nudge (default method against itself).
  const PrecisionMethod def{"native", Integrator::kSemiImplicitEuler, 4, 8, 3};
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
  }
  return s;
}

std::string precision_csv(const PrecisionStudy& s) {
  std::string out =
      "method,backend,integrator,substeps,velocity_iterations,position_iterations,"
      "cost_us_per_step,error,unstable\n";
  for (const PrecisionPoint& p : s.points)
    out += fmt::format("{},{},{},{},{},{},{:.6g},{:.6g},{}\n", p.method.curve(), p.method.backend,
                       p.method.backend == "box2d" ? "box2d" : integrator_name(p.method.integrator),
                       p.method.substeps, p.method.velocity_iterations,
                       p.method.position_iterations, p.cost_us, p.error, p.unstable ? 1 : 0);
  return out;
}

std::string precision_svg(const PrecisionStudy& s, const std::string& title) {
  constexpr double W = 760, H = 500, L = 80, R = 230, T = 40, B = 60;
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const PrecisionPoint& p : s.points) {
    if (p.unstable || !(p.error > 0) || !(p.cost_us > 0)) continue;
    xmin = std::min(xmin, std::log10(p.cost_us));
    xmax = std::max(xmax, std::log10(p.cost_us));
    ymin = std::min(ymin, std::log10(p.error));
    ymax = std::max(ymax, std::log10(p.error));
  }
  if (xmin > xmax) xmin = 0, xmax = 1, ymin = -1, ymax = 0;
  xmin = std::floor(xmin), xmax = std::ceil(xmax) + (std::ceil(xmax) == std::floor(xmin));
  ymin = std::floor(ymin), ymax = std::ceil(ymax) + (std::ceil(ymax) == std::floor(ymin));
  const auto px = [&](double c) {
    return L + (std::log10(c) - xmin) / (xmax - xmin) * (W - L - R);
  };
  const auto py = [&](double e) {
    return H - B - (std::log10(e) - ymin) / (ymax - ymin) * (H - T - B);
  };
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n<text x=\"{}\" y=\"22\" font-size=\"14\">{}</text>\n",
      W, H, L, title);
  for (double d = xmin; d <= xmax; ++d) {
    const double x = px(std::pow(10.0, d));
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
        "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">1e{4:g}</text>\n",
        x, T, H - B, H - B + 18, d);
  }
  for (double d = ymin; d <= ymax; ++d) {
    const double y = py(std::pow(10.0, d));
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">1e{5:g}</text>\n",
        L, y, W - R, L - 6, y + 4, d);
  }
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">cost (µs per simulated step)"
      "</text>\n<text x=\"20\" y=\"{}\" transform=\"rotate(-90 20 {})\" "
      "text-anchor=\"middle\">RMS position error / body length at {} steps</text>\n",
      (L + W - R) / 2, H - 16, (T + H - B) / 2, (T + H - B) / 2, s.horizon);
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};
  std::map<std::string, std::vector<const PrecisionPoint*>> curves;
  std::vector<std::string> order;
  for (const PrecisionPoint& p : s.points) {
    if (!curves.count(p.method.curve())) order.push_back(p.method.curve());
    curves[p.method.curve()].push_back(&p);
  }
  for (std::size_t k = 0; k < order.size(); ++k) {
    const char* color = colors[k % 6];
    std::string pts;
    for (const PrecisionPoint* p : curves[order[k]]) {
      if (p->unstable || !(p->error > 0)) continue;
      pts += fmt::format("{:.1f},{:.1f} ", px(p->cost_us), py(p->error));
      out += fmt::format(
          "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" fill=\"{}\"><title>{}: "
          "{:.3g} µs, {:.3g}</title></circle>\n",
          px(p->cost_us), py(p->error), color, p->method.label(), p->cost_us, p->error);
    }
    out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\"/>\n", pts, color);
    out += fmt::format(
        "<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"3\" fill=\"{}\"/><text "
        "x=\"{}\" y=\"{}\">{}</text>\n",
        W - R + 16, T + 20 * k + 8, color, W - R + 36, T + 20 * k + 13, order[k]);
  }
  return out + "</svg>\n";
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
  const auto begin = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(dynamic)
  for (std::size_t k = 0; k < index.size(); ++k)
    d[k] = evaluate(genome_at(e, index[k]), x, c, 0).displacement;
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
  const Experiment screen = with_method(e, {"native", Integrator::kSemiImplicitEuler, 4, 8, 3});
  std::vector<int> index;
  constexpr int kChunk = 32;
  while (static_cast<int>(index.size()) < count) {
    std::vector<char> ok(kChunk, 0);
    const int first = g.drawn;
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < kChunk; ++k) ok[k] = evaluate(genome_at(e, first + k), screen, c, 0).viable;
    for (int k = 0; k < kChunk && static_cast<int>(index.size()) < count; ++k, ++g.drawn)
      if (ok[k]) index.push_back(first + k);
  }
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
