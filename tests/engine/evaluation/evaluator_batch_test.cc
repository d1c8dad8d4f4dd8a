// The food tests run as the lanes of a batch: every result is the same to the bit at every
// batch width (physics.batch_lanes), with a replay watching (which runs them one by one) or
// not, over random genomes viable and not and over the shipped experiments.
#include <gtest/gtest.h>

#include <filesystem>

#include "engine/config/embedded_experiments.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/evaluator.h"
#include "genome/genome_file.h"
#include "genome/genome_random.h"
#include "physics_native/native_solver.h"
#include "plugins/first_party.h"
#include "tests/engine/evaluation/expect_evaluation.h"

namespace animat {
namespace {

using test::expect_same;

Experiment short_quick() {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.model.development.steps = 400;
  e.model.tests.locomotion_steps = 400;
  e.model.tests.food_steps = 600;
  e.model.tests.food_distance_min = 30;  // close enough that some bodies reach the food
  e.model.tests.food_distance_max = 60;
  return e;
}

Evaluation at_width(const Genome& g, Experiment e, int width, std::uint64_t seed,
                    EvaluationObserver* observer = nullptr) {
  e.model.physics.batch_lanes = width;
  const auto parts = first_party_components().parts(e);
  return evaluate(g, e, *parts, seed, observer);
}

void expect_same_work(const Evaluation& a, const Evaluation& b, const std::string& what) {
  expect_same(a, b, what);
  EXPECT_EQ(a.simulated_steps, b.simulated_steps) << what;
}

// Counts what a replay would record.
class Counter final : public EvaluationObserver {
 public:
  void begin_phase(std::string_view, const BodySimulation&, const FoodParticle*) override {
    ++phases;
  }
  void after_step(const BodySimulation&) override { ++steps; }
  void end_phase(const BodySimulation&, std::string_view) override {}
  int phases = 0, steps = 0;
};

TEST(EvaluatorBatch, EveryWidthGivesTheSameResultOnRandomGenomes) {
  const Experiment e = short_quick();
  std::vector<Genome> genomes{
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/embryo_1015.yaml"),
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/spinner_seed8.yaml"),
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed2.yaml"),
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed6.yaml")};
  for (int i = 0; i < 12; ++i) {
    Rng rng(derive_seed(77, {static_cast<std::uint64_t>(i)}));
    genomes.push_back(random_genome(RandomGenomeParams{}, rng));
  }
  int viable = 0, reached = 0;
  for (std::size_t g = 0; g < genomes.size(); ++g) {
    const Evaluation one = at_width(genomes[g], e, 1, g);
    viable += one.viable;
    for (int n = 0; n < kNumFoodTests; ++n) reached += one.viable && one.remaining[n] == 0;
    for (int width : {2, 3, 4, 8})
      expect_same_work(one, at_width(genomes[g], e, width, g),
                       "genome " + std::to_string(g) + ", width " + std::to_string(width));
    Counter counter;
    expect_same_work(one, at_width(genomes[g], e, 4, g, &counter),
                     "genome " + std::to_string(g) + " watched");
    if (one.viable) {
      EXPECT_EQ(counter.phases, 6) << g;
    }
  }
  EXPECT_GT(viable, 0);
  EXPECT_GT(reached, 0);  // some lanes were retired early, at their food
  RecordProperty("viable", viable);
  RecordProperty("food_reached", reached);
}

TEST(EvaluatorBatch, EveryWidthGivesTheSameResultUnderTheShippedExperiments) {
  const Genome g = read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/spinner_seed8.yaml");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ANIMAT_SOURCE_DIR "/experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    const Experiment e = read_experiment_file(entry.path());
    const Evaluation one = at_width(g, e, 1, 5);
    expect_same_work(one, at_width(g, e, 4, 5), entry.path().filename().string());
    ++files;
  }
  EXPECT_GE(files, 5);
}

// Box2D steps one body at a time: the width changes nothing there either.
TEST(EvaluatorBatch, ABackendThatDoesNotBatchGivesTheSameResultAtEveryWidth) {
  Experiment e = short_quick();
  e.backend = "box2d";
  const Genome g = read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/spinner_seed8.yaml");
  expect_same_work(at_width(g, e, 1, 3), at_width(g, e, 4, 3), "box2d");
}

}  // namespace
}  // namespace animat
