#include "engine/studies/stability_study.h"

#include <Eigen/Eigenvalues>

#include <chrono>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "base/first_error.h"
#include "base/input_error.h"
#include "base/progress.h"
#include "base/rng.h"
#include "engine/body/body_topology.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/model/ordered_sum.h"
#include "genome/genome_random.h"
#include "genome/grn_viability.h"

namespace animat {
namespace {

struct Method {
  std::string backend;
  Integrator integrator;
  std::string name;
};

const Method kMethods[] = {
    {"native", Integrator::kSemiImplicitEuler, "native/semi_implicit_euler"},
    {"native", Integrator::kVelocityVerlet, "native/velocity_verlet"},
    {"native", Integrator::kRk4, "native/rk4"},
    {"box2d", Integrator::kSemiImplicitEuler, "box2d"},
};

Experiment configured(Experiment e, const Method& m, double stiffness, int substeps) {
  e.model.physics.spring_k *= stiffness;
  e.model.physics.integrator = m.integrator;
  // The step under test in whichever phase the scene runs: the embryo's are development steps.
  e.model.physics.substeps = substeps;
  e.model.physics.development_substeps = substeps;
  e.model.physics.box2d.substeps = substeps;
  return e;
}

// Cells moved by up to 1 u and given velocities of up to `speed` u/step, from `seed`.
void perturb(BodySimulation& sim, std::uint64_t seed, double speed) {
  SimulationSnapshot s = sim.snapshot();
  Rng rng(seed);
  for (int i = 0; i < s.state.num_cells(); ++i) {
    s.state.x[i] += rng.uniform(-1.0, 1.0);
    s.state.y[i] += rng.uniform(-1.0, 1.0);
    s.state.vx[i] += rng.uniform(-speed, speed);
    s.state.vy[i] += rng.uniform(-speed, speed);
  }
  sim.restore(s);
}

bool survives(const Experiment& e, const std::string& backend, const Components& c, int steps,
              std::uint64_t seed) {
  BodySimulation sim = start_scene(e, backend, c);
  perturb(sim, seed, 0.5);
  for (int s = 0; s < steps; ++s)
    if (!advance_scene(sim, e.model)) return false;
  return true;
}

double energy(const BodySimulation& sim, double k, double m) {
  const StateView s = sim.state();
  double e = 0.5 * m * ordered_sum((s.vx.square() + s.vy.square()));
  const BodyScene& sc = sim.scene();
  for (int j = 0; j < sc.num_springs(); ++j) {
    const Edge& ed = sc.springs[j];
    const double d = std::hypot(s.x[ed.a] - s.x[ed.b], s.y[ed.a] - s.y[ed.b]) - sc.rest0[j];
    e += 0.5 * k * d * d;
  }
  return e;
}

// The adult with drag, pressure, damping and actuation off: springs alone conserve energy.
double energy_drift(Experiment e, const std::string& backend, const Components& c, int steps,
                    std::uint64_t seed) {
  PhysicsParams& p = e.model.physics;
  p.drag_normal = p.drag_tangential = p.pressure_k = p.spring_c = 0.0;
  e.scene.waveform.amplitude = 0.0;
  BodySimulation sim = start_scene(e, backend, c);
  SimulationSnapshot snap = sim.snapshot();
  Rng rng(seed);
  for (int i = 0; i < snap.state.num_cells(); ++i) {
    snap.state.vx[i] = rng.uniform(-0.05, 0.05);
    snap.state.vy[i] = rng.uniform(-0.05, 0.05);
  }
  sim.restore(snap);
  const double e0 = energy(sim, p.spring_k, p.cell_mass);
  double worst = 0.0;
  for (int s = 0; s < steps; ++s) {
    if (!sim.step()) return std::numeric_limits<double>::quiet_NaN();
    worst = std::max(worst, std::abs(energy(sim, p.spring_k, p.cell_mass) - e0) / e0);
  }
  return worst;
}

}  // namespace

double max_eigenfrequency(const StateView& body, const BodyScene& scene, double k, double m) {
  const int n = body.num_cells();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  for (const Edge& e : scene.springs) {
    Eigen::Vector2d u(body.x[e.b] - body.x[e.a], body.y[e.b] - body.y[e.a]);
    u.normalize();
    const Eigen::Matrix2d block = k * u * u.transpose();
    K.block<2, 2>(2 * e.a, 2 * e.a) += block;
    K.block<2, 2>(2 * e.b, 2 * e.b) += block;
    K.block<2, 2>(2 * e.a, 2 * e.b) -= block;
    K.block<2, 2>(2 * e.b, 2 * e.a) -= block;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(K, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()) / m);
}

std::vector<StabilityRow> run_stability_grid(const Experiment& adult, const Experiment& embryo,
                                             const StabilityGrid& grid, const Components& c) {
  BodyScene adult_scene;
  const BodyState adult_body = scene_body(adult);
  build_adult_topology(adult_body, adult_scene);
  std::vector<StabilityRow> rows;
  for (const auto* scene : {&adult, &embryo})
    for (double k : grid.stiffness)
      for (const Method& m : kMethods)
        for (int s : grid.substeps) {
          StabilityRow r;
          r.scene = scene->name;
          r.method = m.name;
          r.stiffness = k;
          r.substeps = s;
          r.h = 1.0 / s;
          if (scene == &adult)
            r.omega_h =
                max_eigenfrequency(adult_body, adult_scene, adult.model.physics.spring_k * k,
                                   adult.model.physics.cell_mass) *
                r.h;
          rows.push_back(r);
        }
  Progress done("bench stability: the grid", static_cast<long long>(rows.size()), "cells");
  FirstError error;
#pragma omp parallel for schedule(dynamic)
  for (std::size_t i = 0; i < rows.size(); ++i) {
    error.run([&] {
      StabilityRow& r = rows[i];
      const Experiment& base = r.scene == adult.name ? adult : embryo;
      const Method* m = nullptr;
      for (const Method& x : kMethods)
        if (x.name == r.method) m = &x;
      const Experiment e = configured(base, *m, r.stiffness, r.substeps);
      for (int seed = 0; seed < grid.seeds; ++seed) {
        ++r.runs;
        if (!survives(e, m->backend, c, grid.steps,
                      derive_seed(1, {i, static_cast<std::uint64_t>(seed)})))
          ++r.blown_up;
      }
      r.energy_drift = &base == &adult
                           ? energy_drift(e, m->backend, c, grid.steps, derive_seed(2, {i}))
                           : std::numeric_limits<double>::quiet_NaN();
      done.add();
    });
  }
  error.rethrow();
  return rows;
}

std::string stability_csv(const std::vector<StabilityRow>& rows) {
  std::string out =
      "scene,method,stiffness_factor,substeps,h_steps,omega_max_h,runs,blown_up,energy_drift\n";
  for (const StabilityRow& r : rows)
    out += fmt::format("{},{},{},{},{},{:.17g},{},{},{:.17g}\n", r.scene, r.method, r.stiffness,
                       r.substeps, r.h, r.omega_h, r.runs, r.blown_up, r.energy_drift);
  return out;
}

std::string stability_summary(const std::vector<StabilityRow>& rows) {
  std::string out =
      fmt::format("{:<10} {:>5} {:<28} {:>14} {:>16} {:>16}\n", "scene", "k", "method",
                  "largest_stable_h", "omega_max_h_there", "drift_at_h_1/4");
  for (std::size_t i = 0; i < rows.size();) {
    std::size_t j = i;
    while (j < rows.size() && rows[j].scene == rows[i].scene &&
           rows[j].stiffness == rows[i].stiffness && rows[j].method == rows[i].method)
      ++j;
    // Rows come finest step last; the largest stable h is the coarsest one from which every
    // finer step is stable too.
    double best_h = 0.0, best_wh = 0.0, drift = std::numeric_limits<double>::quiet_NaN();
    for (std::size_t k = j; k-- > i;) {
      if (rows[k].blown_up > 0) break;
      best_h = rows[k].h;
      best_wh = rows[k].omega_h;
    }
    for (std::size_t k = i; k < j; ++k)
      if (rows[k].substeps == 4) drift = rows[k].energy_drift;
    out +=
        fmt::format("{:<10} {:>5} {:<28} {:>14} {:>16} {:>16}\n", rows[i].scene, rows[i].stiffness,
                    rows[i].method, best_h > 0 ? fmt::format("1/{:g}", 1.0 / best_h) : "none",
                    best_wh > 0 ? fmt::format("{:.2f}", best_wh) : "-",
                    std::isnan(drift) ? "-" : fmt::format("{:.2e}", drift));
    i = j;
  }
  return out;
}

std::vector<GenomeStability> run_genome_stability(const Experiment& e,
                                                  const std::vector<std::string>& backends,
                                                  const std::vector<int>& counts,
                                                  const Components& c) {
  std::vector<GenomeStability> out;
  for (std::size_t bi = 0; bi < backends.size(); ++bi) {
    const std::string& b = backends[bi];
    const int count = counts[bi];
    Experiment x = e;
    x.backend = b;
    x.task = "locomotion";
    GenomeStability g;
    g.backend = b;
    g.genomes = count;
    const auto begin = std::chrono::steady_clock::now();
    std::vector<int> kind(count, 0);  // 0 completed, 1 rejected, 2 unstable, 3 crashed, 4 still
    std::vector<std::string> reason(count);
    const auto classify = [&](int i) {
      const Genome genome = random_genome_at(RandomGenomeParams{},
                                             static_cast<std::uint64_t>(e.crossval.genomes_seed),
                                             static_cast<std::uint64_t>(i));
      const Evaluation ev = evaluate(genome, x, c, 0);
      if (ev.reason.rfind("(i)", 0) == 0) {
        kind[i] = 1;
      } else if (ev.reason.rfind("(iii)", 0) == 0) {
        kind[i] = 4;
      } else if (ev.reason.rfind("unstable", 0) == 0) {
        kind[i] = 2;
        // "... unstable at step 12: speed of cell 3 is 51" -> the guard's quantity.
        const std::size_t at = ev.reason.find(": ", ev.reason.find("at step"));
        const std::string rest = at == std::string::npos ? ev.reason : ev.reason.substr(at + 2);
        reason[i] = rest.substr(0, rest.find(' '));
      }
    };
    // Bad input (a plugin's failure value, a configuration refused) ends the study; anything
    // else a genome throws is counted as a crash of that genome.
    Progress done(fmt::format("bench stability: random genomes on {}", b), count, "genomes");
    FirstError input_error;
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < count; ++i) {
      input_error.run([&] {
        try {
          classify(i);
        } catch (const InputError&) {
          throw;
        } catch (...) {
          kind[i] = 3;
        }
        done.add();
      });
    }
    input_error.rethrow();
    for (int i = 0; i < count; ++i) {
      g.completed += kind[i] == 0;
      g.rejected += kind[i] == 1;
      g.unstable += kind[i] == 2;
      g.crashed += kind[i] == 3;
      g.still += kind[i] == 4;
      if (kind[i] == 2) ++g.reasons[reason[i]];
    }
    g.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    out.push_back(g);
  }
  return out;
}

std::string genome_stability_report(const std::vector<GenomeStability>& gs) {
  std::string out = fmt::format("{:<8} {:>8} {:>14} {:>18} {:>10} {:>9} {:>8} {:>9}  {}\n",
                                "backend", "genomes", "rejected_(i)", "no_actuation_(iii)",
                                "completed", "unstable", "crashed", "seconds", "guard reasons");
  for (const GenomeStability& g : gs) {
    std::string reasons;
    for (const auto& [k, v] : g.reasons)
      reasons += fmt::format("{}{}: {}", reasons.empty() ? "" : ", ", k, v);
    out += fmt::format("{:<8} {:>8} {:>14} {:>18} {:>10} {:>9} {:>8} {:>9.1f}  {}\n", g.backend,
                       g.genomes, g.rejected, g.still, g.completed, g.unstable, g.crashed,
                       g.seconds, reasons.empty() ? "-" : reasons);
  }
  return out;
}

}  // namespace animat
