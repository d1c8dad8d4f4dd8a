// Body shapes: the principal-axis extents and classes of known point sets; a genome that grows a
// line keeps every cell on the axis to the bit through its whole evaluation (development, test
// 1, four food tests with the food off the axis), whatever its GRN actuates; a placement jitter
// of a few degrees makes the same genome's line buckle into a body with chambers; the new keys
// at the values older files mean leave an experiment's hash as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <string_view>

#include <fmt/format.h>

#include "engine/evaluation/body_shape.h"
#include "engine/evaluation/evaluator.h"
#include "genome/genome_file.h"
#include "genome/genome_random.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

BodyState cells_at(std::initializer_list<std::array<double, 2>> xy) {
  BodyState s;
  s.x.resize(static_cast<Eigen::Index>(xy.size()));
  s.y.resize(s.x.size());
  Eigen::Index i = 0;
  for (const auto& [x, y] : xy) s.x[i] = x, s.y[i++] = y;
  return s;
}

TEST(BodyShape, ExtentsAndClassesOfKnownBodies) {
  const BodyShape line = body_shape(cells_at({{0, 0}, {16, 0}, {32, 0}, {48, 0}}), 0);
  EXPECT_EQ(line.kind, ShapeClass::kLine);
  EXPECT_EQ(line.cells, 4);
  EXPECT_DOUBLE_EQ(line.along, 48.0);
  EXPECT_EQ(line.across, 0.0);
  // A line along a diagonal is a line too.
  const BodyShape diagonal = body_shape(cells_at({{0, 0}, {10, 10}, {20, 20}}), 0);
  EXPECT_EQ(diagonal.kind, ShapeClass::kLine);
  EXPECT_NEAR(diagonal.along, std::hypot(20.0, 20.0), 1e-12);
  // Bent, no chamber: a chain; with a chamber: chambered.
  const BodyState bent = cells_at({{0, 0}, {16, 0}, {32, 2}, {48, 0}});
  EXPECT_EQ(body_shape(bent, 0).kind, ShapeClass::kChain);
  EXPECT_NEAR(body_shape(bent, 0).across, 2.0, 0.3);  // the axis tilts a little
  EXPECT_EQ(body_shape(bent, 1).kind, ShapeClass::kChambered);
  EXPECT_EQ(shape_class_name(ShapeClass::kLine), "line");
}

// Fails the test at the first step where a cell leaves the x axis.
class OnTheAxis : public EvaluationObserver {
 public:
  void begin_phase(std::string_view name, const BodySimulation& sim,
                   const FoodParticle* food) override {
    phase_ = std::string(name);
    if (food) food_off_axis_ += std::abs(food->y) > 1.0;
    after_step(sim);
  }
  void after_step(const BodySimulation& sim) override {
    ++steps_;
    const double off = sim.state().y.abs().maxCoeff();
    if (off != 0.0 && first_off_.empty()) first_off_ = fmt::format("{}: {} u", phase_, off);
  }
  void end_phase(const BodySimulation&, std::string_view) override {}
  std::string first_off_;
  long long steps_ = 0;
  int food_off_axis_ = 0;

 private:
  std::string phase_;
};

Experiment chemotaxis() {
  return read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/chemotaxis.yaml");
}

TEST(BodyShape, ALineStaysOnItsAxisToTheBitThroughAWholeEvaluation) {
  const Experiment e = chemotaxis();
  const Components& parts = first_party_components();
  // The ten-seed study's seed-1 champion (a swimming line), and random genomes that grow lines
  // on the x axis: each actuates in its own way.
  std::vector<Genome> lines{
      read_genome_file(ANIMAT_SOURCE_DIR "/docs/chemotaxis/study_any_shape/seed_1/champion.yaml")};
  for (std::uint64_t k = 0; lines.size() < 4 && k < 400; ++k) {
    const Genome g = random_genome_at(RandomGenomeParams{}, 7, k);
    const BodyShape s = grown_shape(g, e, parts);
    if (s.kind == ShapeClass::kLine && s.cells >= 3 && s.across == 0.0) lines.push_back(g);
  }
  ASSERT_EQ(lines.size(), 4u);
  int viable = 0;
  for (std::size_t k = 0; k < lines.size(); ++k) {
    OnTheAxis watch;
    const Evaluation ev = evaluate(lines[k], e, parts, 5, &watch);
    EXPECT_TRUE(watch.first_off_.empty())
        << "genome " << k << " left the axis in " << watch.first_off_;
    EXPECT_TRUE(ev.line) << k;
    EXPECT_EQ(ev.chambers, 0) << k;
    if (!ev.viable) continue;
    ++viable;
    EXPECT_EQ(watch.food_off_axis_, 4) << k;  // every food test, food off the axis
    EXPECT_GT(watch.steps_, e.model.tests.locomotion_steps + 4 * 100) << k;
  }
  EXPECT_GE(viable, 1);
}

TEST(BodyShape, AFewDegreesOfJitterMakeALineBuckleIntoChambers) {
  Experiment e = chemotaxis();
  const Components& parts = first_party_components();
  const Genome g =
      read_genome_file(ANIMAT_SOURCE_DIR "/docs/chemotaxis/study_any_shape/seed_1/champion.yaml");
  EXPECT_EQ(grown_shape(g, e, parts).kind, ShapeClass::kLine);
  // A jitter of a few degrees: the line buckles into a body with chambers.
  e.model.development.placement_jitter_deg = 5;
  const BodyShape jittered = grown_shape(g, e, parts);
  EXPECT_EQ(jittered.kind, ShapeClass::kChambered);
  EXPECT_GT(jittered.across, 2 * e.model.physics.cell_radius);
  // Another seed, another body; the same seed, the same bits.
  e.model.development.jitter_seed = 1;
  const BodyShape other = grown_shape(g, e, parts);
  EXPECT_NE(other.along, jittered.along);
  EXPECT_EQ(grown_shape(g, e, parts).along, other.along);
}

TEST(BodyShape, KeysAddedForTheShapeLeaveOlderExperimentsTheirHash) {
  Experiment e = chemotaxis();
  const std::string before = experiment_values_yaml(e);
  EXPECT_EQ(before.find("rotation_max_deg"), std::string::npos);
  EXPECT_EQ(before.find("no_lines_from"), std::string::npos);
  e.model.development.rotation_max_deg = 90;
  e.ga.no_lines_from = 0;
  const std::string after = experiment_values_yaml(e);
  EXPECT_NE(after.find("rotation_max_deg: 90"), std::string::npos);
  EXPECT_NE(after.find("no_lines_from: 0"), std::string::npos);
  // The commented file names every key, at any value.
  EXPECT_NE(experiment_to_yaml(chemotaxis()).find("rotation_max_deg: 180"), std::string::npos);
}

}  // namespace
}  // namespace animat
