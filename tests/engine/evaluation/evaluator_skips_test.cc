// Every skip of `skips` saves work without changing a result: the same evaluation, bit for bit,
// with each one switched off, over random genomes viable and not.
#include <gtest/gtest.h>

#include "engine/config/embedded_experiments.h"
#include "engine/evaluation/evaluation_locomotion.h"
#include "engine/evaluation/evaluator.h"
#include "genome/genome_file.h"
#include "genome/genome_random.h"
#include "plugins/first_party.h"
#include "tests/engine/evaluation/expect_evaluation.h"

namespace animat {
namespace {

using test::expect_same;

TEST(EvaluatorSkips, SwitchingASkipOffChangesNoResult) {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.model.development.steps = 400;
  e.model.tests.locomotion_steps = 400;
  e.model.tests.food_steps = 600;
  e.model.tests.food_distance_min = 30;  // close enough that some bodies reach the food
  e.model.tests.food_distance_max = 60;
  // (iii) over all of test 1: most random genomes relax once and stop, and would fail it at
  // the default window before any skip is exercised.
  e.model.tests.actuation_window = 1.0;
  std::vector<Genome> genomes{
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml")};
  for (int i = 0; i < 12; ++i) {
    Rng rng(derive_seed(77, {static_cast<std::uint64_t>(i)}));
    genomes.push_back(random_genome(RandomGenomeParams{}, rng));
  }
  int viable = 0, reached = 0, saved = 0;
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    const Evaluation base = evaluate(genomes[g], e, first_party_components(), g);
    viable += base.viable;
    for (int n = 0; n < kNumFoodTests; ++n) reached += base.viable && base.remaining[n] == 0;
    for (int skip = 0; skip < 8; ++skip) {
      Experiment off = e;
      if (skip == 0) off.model.skips.prune_grn = false;
      if (skip == 1) off.model.skips.stop_at_food = false;
      if (skip == 2) off.model.skips.viability_early_out = false;
      if (skip == 3) off.model.skips.reuse_topology = false;
      if (skip == 4) off.model.skips.chambers_only_in_adult = false;
      if (skip == 5) off.model.skips.silent_inputs = false;
      if (skip == 6) off.model.skips.diffusive_products_only = false;
      if (skip == 7) off.model.skips.actuation_precheck = false;
      const Evaluation other = evaluate(genomes[g], off, first_party_components(), g);
      expect_same(base, other, "genome " + std::to_string(g) + ", skip " + std::to_string(skip));
      saved += other.simulated_steps > base.simulated_steps;
    }
  }
  EXPECT_GT(viable, 0);
  EXPECT_GT(saved, 0);  // some skip really saved steps on these genomes
  RecordProperty("viable", viable);
  RecordProperty("food_reached", reached);
}

// skips.actuation_precheck decides viability (iii) from the controller alone: on every matured
// body its verdict must be the one the simulated test 1 reaches, and running it must leave the
// simulation as it was (the test that follows is the same to the bit).
TEST(EvaluatorSkips, ActuationPrecheckAgreesWithTheSimulatedTest) {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.model.development.steps = 600;
  e.model.tests.locomotion_steps = 300;
  const Components& c = first_party_components();
  // Over all of test 1 and over its last quarter (few random genomes actuate to the end).
  for (const double window : {1.0, 0.25}) {
    e.model.tests.actuation_window = window;
    const ModelParams& p = e.model;
    const int wanted = window == 1.0 ? 5 : 1;
    int actuating = 0, still = 0;
    for (int i = 0; i < 600 && (actuating < wanted || still < 5); ++i) {
      const Genome genome =
          random_genome_at(RandomGenomeParams{}, 3, static_cast<std::uint64_t>(i));
      auto make = [&] {
        auto sim = std::make_unique<BodySimulation>(p, c.backend(e.backend, e),
                                                    c.controller(e.scene.controller, e, genome));
        sim->start_zygote();
        return sim;
      };
      const auto checked = make(), plain = make();
      if (!checked->develop() || !plain->develop() || checked->num_cells() < 3) continue;
      const bool ahead = outputs_vary_in_locomotion_test(*checked, p);
      const LocomotionResult after = run_locomotion_test(*checked, p);
      const LocomotionResult alone = run_locomotion_test(*plain, p);
      ASSERT_FALSE(alone.instability) << "genome " << i;
      EXPECT_EQ(ahead, alone.outputs_vary) << "genome " << i << ", window " << window;
      EXPECT_EQ(after.outputs_vary, alone.outputs_vary) << "genome " << i;
      EXPECT_EQ(after.displacement, alone.displacement) << "genome " << i;
      EXPECT_EQ(checked->state().x[0], plain->state().x[0]) << "genome " << i;
      (ahead ? actuating : still) += 1;
    }
    EXPECT_GE(actuating, wanted) << window;
    EXPECT_GE(still, 5) << window;
    RecordProperty(window == 1.0 ? "actuating" : "actuating_late", actuating);
  }
}

// The backends rebuild their scene differently (Box2D keeps its joints, and their warm-start
// impulses, across set_scene): keeping the scene while the graph is unchanged must not change
// a Box2D development either; nor must the other skips that touch Box2D's scene.
TEST(EvaluatorSkips, SwitchingASkipOffChangesNoBox2dResult) {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.backend = "box2d";
  e.model.development.steps = 400;
  e.model.tests.locomotion_steps = 200;
  e.model.tests.food_steps = 100;
  const Genome g = read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml");
  const Evaluation base = evaluate(g, e, first_party_components(), 5);
  for (int skip = 0; skip < 4; ++skip) {
    Experiment off = e;
    if (skip == 0) off.model.skips.reuse_topology = false;
    if (skip == 1) off.model.skips.chambers_only_in_adult = false;
    if (skip == 2) off.model.skips.box2d_point_masses = false;
    // Box2D's position pass, which has nothing to correct in joints with open limits.
    if (skip == 3) off.model.physics.box2d.position_iterations = 1;
    expect_same(base, evaluate(g, off, first_party_components(), 5),
                "embryo_1015 on box2d, skip " + std::to_string(skip));
  }
  EXPECT_GE(base.cells, 3);
}

}  // namespace
}  // namespace animat
