// Cross-validation and the statistics it reports: a backend agrees with itself exactly, the
// two backends agree on the pulsating scene at short horizons, the genome comparison is the
// same for any thread count, and test 1 measures what it claims.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <sstream>

#include "base/statistics.h"
#include "engine/evaluation/evaluation_locomotion.h"
#include "engine/studies/crossval.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

const Components& make = first_party_components();

Experiment pulsating() {
  return read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_pulsating.yaml");
}

TEST(Statistics, SpearmanAndMedian) {
  const std::vector<double> a{1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(spearman(a, std::vector<double>{10, 20, 30, 40, 50}), 1.0);
  EXPECT_DOUBLE_EQ(spearman(a, std::vector<double>{5, 4, 3, 2, 1}), -1.0);
  EXPECT_NEAR(spearman(a, std::vector<double>{2, 1, 4, 3, 5}), 0.8, 1e-15);  // 1 - 6*4/120
  EXPECT_EQ(ranks(std::vector<double>{3, 1, 3, 2}), (std::vector<double>{3.5, 1, 3.5, 2}));
  EXPECT_TRUE(std::isnan(spearman(a, std::vector<double>{1, 1, 1, 1, 1})));
  EXPECT_EQ(median(std::vector<double>{4, 1, 3}), 3.0);
  EXPECT_EQ(median(std::vector<double>{4, 1, 3, 2}), 2.5);
  EXPECT_EQ(mean(std::vector<double>{1, 2, 6}), 3.0);
}

TEST(Crossval, ABackendAgreesWithItselfExactly) {
  Experiment e = pulsating();
  e.crossval.backends = {"native", "native"};
  e.crossval.horizons = {1, 10, 100};
  e.crossval.perturbation = 0;
  const auto rows = run_crossval(e, make);
  ASSERT_EQ(rows.size(), 3u);
  for (const CrossvalRow& r : rows) {
    EXPECT_EQ(r.rms_over_length, 0.0);
    EXPECT_EQ(r.com_rel_diff, 0.0);
    EXPECT_EQ(r.cells_a, 14);
  }
}

// Measured on this scene: RMS 0.19 % of the body length and 2.7 % of displacement at 100 steps
// (float Box2D with explicit drag against the native implicit solver); 5 % and 1 % leave room
// for compiler-dependent rounding without letting a broken backend pass (a missing force
// moves the body by a different amount entirely).
TEST(Crossval, BackendsAgreeOnThePulsatingScene) {
  Experiment e = pulsating();
  e.crossval.horizons = {10, 100};
  const auto rows = run_crossval(e, make);
  ASSERT_EQ(rows.size(), 4u);  // box2d, then the perturbed native run, at each horizon
  EXPECT_EQ(rows[1].backend_b, "box2d");
  EXPECT_LT(rows[1].rms_over_length, 0.01);
  EXPECT_LT(std::abs(rows[1].com_rel_diff), 0.05);
  EXPECT_GT(rows[1].com_a, 1.0);
  // A 1e-6 u perturbation of the start has not grown yet at 100 steps.
  EXPECT_EQ(rows[3].backend_b, "native+1e-06u");
  EXPECT_LT(rows[3].rms_over_length, 1e-6);
}

TEST(Crossval, CsvHasOneWellFormedRowPerHorizonAndPair) {
  Experiment e = pulsating();
  e.crossval.horizons = {1, 5};
  const auto rows = run_crossval(e, make);
  std::string csv = crossval_csv_header();
  for (const auto& r : rows) csv += crossval_csv_row(r);
  std::istringstream in(csv);
  std::string line;
  int n = 0;
  const auto fields = [](const std::string& l) { return std::count(l.begin(), l.end(), ','); };
  std::getline(in, line);
  const auto header_fields = fields(line);
  while (std::getline(in, line)) {
    EXPECT_EQ(fields(line), header_fields) << line;
    ++n;
  }
  EXPECT_EQ(n, 4);
}

Experiment short_genomes() {
  Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/crossval_embryo.yaml");
  e.model.development.steps = 300;
  e.model.tests.locomotion_steps = 300;
  e.model.tests.settle_steps = 20;
  e.crossval.backends = {"native", "native"};
  return e;
}

TEST(Crossval, GenomeComparisonIsTheSameForAnyThreadCount) {
  const Experiment e = short_genomes();
  omp_set_num_threads(1);
  const GenomeCrossval one = run_genome_crossval(e, 3, make);
  omp_set_num_threads(2);
  const GenomeCrossval two = run_genome_crossval(e, 3, make);
  EXPECT_EQ(one.index, two.index);
  EXPECT_EQ(one.displacement, two.displacement);
  ASSERT_EQ(one.index.size(), 3u);
  EXPECT_EQ(one.displacement[0], one.displacement[1]);  // the same backend twice
  for (int c : one.cells) EXPECT_GE(c, e.model.tests.min_cells);
  EXPECT_NE(genome_crossval_report(one, 3).find("spearman"), std::string::npos);
}

TEST(Locomotion, PulsationSwimsForwardAndAStillBodyIsNotViable) {
  Experiment e = pulsating();
  e.model.tests.locomotion_steps = 2000;
  BodySimulation swim = start_scene(e, "native", make);
  const LocomotionResult r = run_locomotion_test(swim, e.model);
  EXPECT_TRUE(r.viable());
  EXPECT_GT(r.displacement, 50.0);  // fast expansion swims toward the pointed end, +x
  EXPECT_GT(r.heading_x, 0.9);

  e.scene.waveform.amplitude = 0.0;
  BodySimulation still = start_scene(e, "native", make);
  const LocomotionResult s = run_locomotion_test(still, e.model);
  EXPECT_FALSE(s.outputs_vary);
  EXPECT_FALSE(s.viable());
  EXPECT_LT(s.displacement, 1e-9);
}

}  // namespace
}  // namespace animat
