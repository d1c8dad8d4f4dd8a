// `animat bench stability`: how the solvers behave as springs stiffen and steps grow, next to
// the theory (explicit integrators are stable while omega_max h < 2), and how many random
// genomes complete development and test 1, are stopped by the guard, or crash.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"

namespace animat {

struct StabilityGrid {
  std::vector<double> stiffness{1, 10, 100};                    // multiples of physics.spring_k
  std::vector<int> substeps{1, 2, 4, 8, 16, 32, 64, 128, 256};  // h = 1 / substeps steps
  int steps = 300;  // simulated steps per run (the embryo: its first development steps)
  int seeds = 2;    // runs per cell, from differently perturbed starts
};

// One scene x stiffness x backend/integrator x step.
struct StabilityRow {
  std::string scene, method;
  double stiffness = 1.0;  // multiple of physics.spring_k
  int substeps = 1;
  double h = 1.0;              // steps
  double omega_h = 0.0;        // omega_max h (adult scene; 0 where not computed)
  int runs = 0, blown_up = 0;  // guard stops
  double energy_drift = 0.0;   // max |E - E0| / E0 of the conservative adult; NaN if unstable
};

// Largest eigenfrequency (1/step) of the springs' stiffness matrix of `body` at rest, for cells
// of mass m: sqrt(lambda_max(K) / m).
double max_eigenfrequency(const StateView& body, const BodyScene& scene, double k, double m);

std::vector<StabilityRow> run_stability_grid(const Experiment& adult, const Experiment& embryo,
                                             const StabilityGrid& grid, const Components& c);
std::string stability_csv(const std::vector<StabilityRow>& rows);
// Per scene, stiffness and method: the largest stable step, next to the explicit limit.
std::string stability_summary(const std::vector<StabilityRow>& rows);

// Random genomes through development and test 1 on each backend.
struct GenomeStability {
  std::string backend;
  int genomes = 0;
  int rejected = 0;  // viability (i) fails on the decoded network: nothing simulated
  // Viability (iii): the body never actuates (with skips.actuation_precheck decided before
  // test 1, whose physics is then not run).
  int still = 0;
  int completed = 0;  // development (and test 1 where it is run) without a guard stop
  int unstable = 0;
  int crashed = 0;                     // an exception other than a guard stop (must be 0)
  std::map<std::string, int> reasons;  // guard quantity -> count
  double seconds = 0.0;
};

// counts[i] random genomes on backends[i] (the first genomes of the same sequence).
std::vector<GenomeStability> run_genome_stability(const Experiment& e,
                                                  const std::vector<std::string>& backends,
                                                  const std::vector<int>& counts,
                                                  const Components& c);
std::string genome_stability_report(const std::vector<GenomeStability>& g);

}  // namespace animat
