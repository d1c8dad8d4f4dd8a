// The stability study: the eigenfrequency against a hand computation, the measured limit of
// the semi-implicit Euler step against the theory, and no crash among random genomes.
#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"
#include "engine/body/body_topology.h"
#include "engine/studies/stability_study.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

TEST(StabilityStudy, EigenfrequencyOfOneSpring) {
  BodyState two;
  two.resize(2);
  two.x << 0, 16;
  two.y << 0, 0;
  BodyScene scene;
  scene.num_cells = 2;
  scene.springs = {{0, 1}};
  // Two masses on a spring: the stretching mode has omega^2 = 2 k / m.
  EXPECT_NEAR(max_eigenfrequency(two, scene, 0.5, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(max_eigenfrequency(two, scene, 50.0, 2.0), std::sqrt(50.0), 1e-12);
}

// Stiff springs (k = 50) on the pulsating adult: semi-implicit Euler blows up where
// omega_max h > 2 and survives where it is well below.
TEST(StabilityStudy, SemiImplicitEulerLimitFollowsTheTheory) {
  const Experiment adult =
      read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_pulsating.yaml");
  StabilityGrid grid;
  grid.stiffness = {100};
  grid.substeps = {1, 32};
  grid.steps = 200;
  grid.seeds = 2;
  const auto rows = run_stability_grid(adult, adult, grid, first_party_components());
  int checked = 0;
  for (const StabilityRow& r : rows) {
    if (r.method != "native/semi_implicit_euler" || r.omega_h == 0) continue;
    if (r.omega_h > 2.0) {
      EXPECT_EQ(r.blown_up, r.runs) << r.substeps;
    }
    if (r.omega_h < 1.0) {
      EXPECT_EQ(r.blown_up, 0) << r.substeps;
    }
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

// The embryo's runs are development steps, so the grid's step is the development step: on the
// stiff embryo explicit velocity Verlet blows up at h = 1 and survives at h = 1/64 (at the
// fixed default of 6 development sub-steps it would do the same at both).
TEST(StabilityStudy, TheEmbryosStepIsTheDevelopmentStep) {
  const Experiment adult =
      read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_pulsating.yaml");
  const Experiment embryo =
      read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_embryo.yaml");
  StabilityGrid grid;
  grid.stiffness = {100};
  grid.substeps = {1, 64};
  grid.steps = 300;
  grid.seeds = 1;
  const auto rows = run_stability_grid(adult, embryo, grid, first_party_components());
  int checked = 0;
  for (const StabilityRow& r : rows) {
    if (r.scene != "embryo" || r.method != "native/velocity_verlet") continue;
    EXPECT_EQ(r.blown_up, r.substeps == 1 ? r.runs : 0) << r.substeps;
    ++checked;
  }
  EXPECT_EQ(checked, 2);
}

TEST(StabilityStudy, RandomGenomesNeverCrash) {
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_embryo.yaml");
  e.model.development.steps = 300;
  e.model.tests.locomotion_steps = 300;
  e.model.tests.settle_steps = 20;
  const auto g = run_genome_stability(e, {"native", "box2d"}, {30, 30}, first_party_components());
  ASSERT_EQ(g.size(), 2u);
  for (const GenomeStability& s : g) {
    EXPECT_EQ(s.crashed, 0) << s.backend;
    EXPECT_EQ(s.rejected + s.still + s.completed + s.unstable, 30) << s.backend;
    EXPECT_GT(s.completed, 0) << s.backend;
  }
}

// Bad input inside the parallel loop (here a backend no plugin provides) ends the study with
// its error instead of being counted as genomes that crashed.
TEST(GenomeStability, BadInputEndsTheStudy) {
  Experiment e;
  e.model.development.steps = 50;
  EXPECT_THROW(run_genome_stability(e, {"no_such_backend"}, {4}, first_party_components()),
               InputError);
}

}  // namespace
}  // namespace animat
