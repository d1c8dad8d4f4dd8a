#include "engine/studies/crossval.h"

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
#include "engine/model/ordered_sum.h"
#include "genome/genome_random.h"

namespace animat {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Trajectory {
  std::vector<BodyState> at;  // state at each horizon (the last one reached if it stopped)
  double com_x0 = 0.0, com_y0 = 0.0;
  double cost_us = 0.0;  // per step
  std::string note;
};

// Moves every cell by `delta` u in a direction that turns by the golden angle from cell to
// cell: no symmetry of the body survives it.
void perturb(BodySimulation& sim, double delta) {
  SimulationSnapshot snap = sim.snapshot();
  for (int i = 0; i < snap.state.num_cells(); ++i) {
    const double a = 2.399963229728653 * i;
    snap.state.x[i] += delta * std::cos(a);
    snap.state.y[i] += delta * std::sin(a);
  }
  sim.restore(snap);
}

Trajectory run_backend(const Experiment& e, const std::string& name, const Components& make,
                       double delta = 0.0) {
  std::vector<int> horizons = e.crossval.horizons;
  std::sort(horizons.begin(), horizons.end());
  BodySimulation sim = start_scene(e, name, make);
  if (delta != 0.0) perturb(sim, delta);
  Trajectory t;
  t.com_x0 = ordered_mean(sim.state().x);
  t.com_y0 = ordered_mean(sim.state().y);
  const auto begin = Clock::now();
  int done = 0;
  for (int h : horizons) {
    while (done < h && t.note.empty()) {
      if (!advance_scene(sim, e.model)) t.note = name + ": " + sim.instability()->describe();
      ++done;
    }
    t.at.push_back(sim.state().copy());
  }
  t.cost_us =
      std::chrono::duration<double, std::micro>(Clock::now() - begin).count() / std::max(done, 1);
  return t;
}

double diameter(const StateView& s, double floor) {
  return std::max(body_diameter(s), floor);
}

double rms_difference(const StateView& a, const StateView& b) {
  if (a.num_cells() != b.num_cells()) return kNaN;
  return std::sqrt(ordered_mean(((a.x - b.x).square() + (a.y - b.y).square())));
}

double displacement(const Trajectory& t, std::size_t k) {
  return std::hypot(ordered_mean(t.at[k].x) - t.com_x0, ordered_mean(t.at[k].y) - t.com_y0);
}

std::string number(double v) {
  return std::isnan(v) ? "nan" : fmt::format("{:.17g}", v);
}

}  // namespace

std::vector<CrossvalRow> run_crossval(const Experiment& e, const Components& make) {
  std::vector<int> horizons = e.crossval.horizons;
  std::sort(horizons.begin(), horizons.end());
  std::vector<Trajectory> runs;
  std::vector<std::string> names = e.crossval.backends;
  for (const std::string& b : names) runs.push_back(run_backend(e, b, make));
  if (e.crossval.perturbation > 0) {
    runs.push_back(run_backend(e, names[0], make, e.crossval.perturbation));
    names.push_back(fmt::format("{}+{}u", names[0], e.crossval.perturbation));
  }
  std::vector<CrossvalRow> rows;
  const Trajectory& a = runs[0];
  for (std::size_t other = 1; other < runs.size(); ++other) {
    const Trajectory& b = runs[other];
    for (std::size_t k = 0; k < horizons.size(); ++k) {
      CrossvalRow r;
      r.scene = e.name;
      r.horizon = horizons[k];
      r.backend_a = names[0];
      r.backend_b = names[other];
      r.cells_a = a.at[k].num_cells();
      r.cells_b = b.at[k].num_cells();
      r.body_length = diameter(a.at[k], 2.0 * e.model.physics.cell_radius);
      r.rms_over_length = rms_difference(a.at[k], b.at[k]) / r.body_length;
      r.com_a = displacement(a, k);
      r.com_b = displacement(b, k);
      r.com_rel_diff = r.com_a > 0 ? (r.com_b - r.com_a) / r.com_a : kNaN;
      r.cost_a_us = a.cost_us;
      r.cost_b_us = b.cost_us;
      r.note = a.note.empty() ? b.note : a.note;
      rows.push_back(r);
    }
  }
  return rows;
}

std::string crossval_csv_header() {
  return "scene,horizon,backend_a,backend_b,cells_a,cells_b,body_length,rms_over_length,"
         "com_displacement_a,com_displacement_b,com_relative_difference,cost_a_us_per_step,"
         "cost_b_us_per_step,note\n";
}

std::string crossval_csv_row(const CrossvalRow& r) {
  std::string note = r.note;
  std::replace(note.begin(), note.end(), ',', ';');
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", r.scene, r.horizon, r.backend_a,
                     r.backend_b, r.cells_a, r.cells_b, number(r.body_length),
                     number(r.rms_over_length), number(r.com_a), number(r.com_b),
                     number(r.com_rel_diff), number(r.cost_a_us), number(r.cost_b_us), note);
}

std::string crossval_table(const std::vector<CrossvalRow>& rows) {
  std::string out;
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const CrossvalRow& r = rows[k];
    if (k == 0 || r.backend_b != rows[k - 1].backend_b) {
      out +=
          fmt::format("{}scene {}: {} vs {}\n", k ? "\n" : "", r.scene, r.backend_a, r.backend_b);
      out += fmt::format("{:>8} {:>7} {:>9} {:>10} {:>12} {:>12} {:>9} {:>11} {:>11}\n", "horizon",
                         "cells", "length_u", "rms/length", "com_a_u", "com_b_u", "rel_diff",
                         "cost_a_us", "cost_b_us");
    }
    const std::string cells = r.cells_a == r.cells_b ? std::to_string(r.cells_a)
                                                     : fmt::format("{}/{}", r.cells_a, r.cells_b);
    out += fmt::format(
        "{:>8} {:>7} {:>9.1f} {:>10.3g} {:>12.4g} {:>12.4g} {:>8.2f}% {:>11.3g} {:>11.3g}\n",
        r.horizon, cells, r.body_length, r.rms_over_length, r.com_a, r.com_b,
        100.0 * r.com_rel_diff, r.cost_a_us, r.cost_b_us);
    if (!r.note.empty() && (k + 1 == rows.size() || rows[k + 1].backend_b != r.backend_b))
      out += fmt::format("stopped: {}\n", r.note);
  }
  return out;
}

namespace {

Genome random_genome_at(const Experiment& e, int index) {
  return random_genome_at(RandomGenomeParams{}, static_cast<std::uint64_t>(e.crossval.genomes_seed),
                          static_cast<std::uint64_t>(index));
}

// Development and test 1 of the genome on one backend: the locomotion task's evaluation.
Evaluation test1_on(const Experiment& e, const std::string& backend, const Genome& g,
                    const Components& make) {
  Experiment one = e;
  one.task = "locomotion";
  one.backend = backend;
  return evaluate(g, one, make, 0);
}

bool unstable(const Evaluation& ev) {
  return ev.reason.rfind("unstable", 0) == 0;
}

}  // namespace

GenomeCrossval run_genome_crossval(const Experiment& e, int count, const Components& make) {
  GenomeCrossval out;
  out.backends = e.crossval.backends;
  const std::size_t nb = out.backends.size();
  out.displacement.assign(nb, {});
  out.unstable.assign(nb, 0);
  out.seconds.assign(nb, 0.0);
  // Candidates in fixed chunks, kept in index order: the same genomes for any thread count.
  constexpr int kChunk = 32;
  auto begin = Clock::now();
  std::optional<Progress> found;
  found.emplace(fmt::format("crossval {}: viable random genomes on {}", e.name, out.backends[0]),
                count, "found");
  while (static_cast<int>(out.index.size()) < count) {
    std::vector<Evaluation> runs(kChunk);
    const int first = out.tried;
    FirstError error;
#pragma omp parallel for schedule(dynamic)
    for (int k = 0; k < kChunk; ++k)
      error.run(
          [&] { runs[k] = test1_on(e, out.backends[0], random_genome_at(e, first + k), make); });
    error.rethrow();
    for (int k = 0; k < kChunk && static_cast<int>(out.index.size()) < count; ++k) {
      ++out.tried;
      if (!runs[k].viable) continue;
      found->add();
      out.index.push_back(first + k);
      out.cells.push_back(runs[k].cells);
      out.displacement[0].push_back(runs[k].displacement);
    }
  }
  out.seconds[0] = std::chrono::duration<double>(Clock::now() - begin).count();
  found.reset();
  for (std::size_t b = 1; b < nb; ++b) {
    std::vector<Evaluation> runs(out.index.size());
    begin = Clock::now();
    Progress done(fmt::format("crossval {}: the genomes on {}", e.name, out.backends[b]),
                  static_cast<long long>(out.index.size()), "genomes");
    FirstError error;
#pragma omp parallel for schedule(dynamic)
    for (std::size_t k = 0; k < out.index.size(); ++k)
      error.run([&] {
        runs[k] = test1_on(e, out.backends[b], random_genome_at(e, out.index[k]), make);
        done.add();
      });
    error.rethrow();
    out.seconds[b] = std::chrono::duration<double>(Clock::now() - begin).count();
    for (const Evaluation& r : runs) {
      out.displacement[b].push_back(r.displacement);  // 0 when not viable there
      out.unstable[b] += unstable(r);
    }
  }
  return out;
}

std::string genome_crossval_report(const GenomeCrossval& g, int min_cells) {
  const std::size_t n = g.displacement[0].size();
  const std::vector<double> cells(g.cells.begin(), g.cells.end());
  std::string out = fmt::format(
      "{} viable random genomes of >= {} cells (of {} drawn; median {} cells); test-1 "
      "displacement (u)\n",
      n, min_cells, g.tried, median(cells));
  out += fmt::format("{:>8} {:>10} {:>10} {:>9} {:>10} {:>9}\n", "backend", "mean_u", "median_u",
                     "unstable", "spearman", "seconds");
  for (std::size_t b = 0; b < g.backends.size(); ++b) {
    const auto& d = g.displacement[b];
    const double rho = b == 0 ? 1.0 : spearman(g.displacement[0], d);
    out += fmt::format("{:>8} {:>10.2f} {:>10.2f} {:>9} {:>10.3f} {:>9.1f}\n", g.backends[b],
                       mean(d), median(d), g.unstable[b], rho, g.seconds[b]);
  }
  return out;
}

std::string genome_crossval_csv(const GenomeCrossval& g) {
  std::string out = "genome_index,cells";
  for (const std::string& b : g.backends) out += fmt::format(",displacement_{}", b);
  out += "\n";
  for (std::size_t k = 0; k < g.index.size(); ++k) {
    out += fmt::format("{},{}", g.index[k], g.cells[k]);
    for (const auto& d : g.displacement) out += fmt::format(",{}", number(d[k]));
    out += "\n";
  }
  return out;
}

}  // namespace animat
