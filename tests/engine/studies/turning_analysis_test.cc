// The turning analyses on a body whose answer is known: a controller that expands each cell by
// its food signal and contracts it by the rest (c_food falls with the distance to the
// particle), so expansion must rank exactly opposite to distance, contraction exactly with
// it, and a cell's average activation must rise on the side the particle is put.
#include <gtest/gtest.h>

#include <cmath>

#include "base/atomic_file.h"
#include "base/rng.h"
#include "base/statistics.h"
#include "engine/body/body_shapes.h"
#include "engine/config/embedded_experiments.h"
#include "engine/config/experiment.h"
#include "engine/model/cell_controller.h"
#include "engine/studies/turning_analysis.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

class FoodFollower final : public CellController {
 public:
  explicit FoodFollower(int max_cells) : out_(Eigen::MatrixXd::Zero(kNumOutputs, max_cells)) {}
  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<FoodFollower>(*this);
  }
  void set_num_cells(int n) override { n_ = n; }
  void copy_cell(int from, int to) override { out_.col(to) = out_.col(from); }
  void set_output(OutputRole role, int cell, double v) override {
    out_(static_cast<int>(role), cell) = v;
  }
  void step(int, const Eigen::MatrixXd& inputs, std::span<const Edge>) override {
    for (int i = 0; i < n_; ++i) {
      const double food = inputs(static_cast<int>(InputRole::kFood), i);
      out_(static_cast<int>(OutputRole::kExpansion), i) = 0.5 * food;
      out_(static_cast<int>(OutputRole::kContraction), i) = 0.5 * (1.0 - food);
    }
  }
  double output(OutputRole role, int cell) const override {
    return out_(static_cast<int>(role), cell);
  }

 private:
  int n_ = 0;
  Eigen::MatrixXd out_;
};

Experiment experiment() {
  Experiment e = parse_experiment(kQuickExperiment, "quick", ".");
  e.model.development.max_cells = 32;
  e.model.food.range = 400;  // the paper's: the particles of these tests are sensed by every cell
  return e;
}

struct Scene {
  Experiment e = experiment();
  BodySimulation sim{e.model, first_party_components().backend("native", e),
                     std::make_unique<FoodFollower>(e.model.development.max_cells)};
  Scene() {
    const int rows[] = {3, 4, 5, 4, 3};  // a round body: cells on every side of its centre
    // Moved off its mirror symmetry by up to 1 u: mirror cells would sit at equal distances
    // from the particle, and ranks of ties that differ in the last bit are noise.
    BodyState body = rows_body(rows, 16.0);
    Rng rng(5);
    for (int i = 0; i < body.num_cells(); ++i) {
      body.x[i] += rng.uniform(-1.0, 1.0);
      body.y[i] += rng.uniform(-1.0, 1.0);
    }
    sim.start_adult(body);
  }
};

TurningOptions short_run() {
  TurningOptions o;
  o.free_steps = 50;
  o.average_steps = 200;
  return o;
}

TEST(TurningAnalysis, CorrelationsWithDistanceHaveTheKnownSign) {
  Scene s;
  const TurningAnalysis a = analyze_turning(s.sim, s.e.model, short_run());
  ASSERT_FALSE(a.instability);
  for (const auto& turn : a.turn) {
    ASSERT_EQ(turn.size(), 200u);
    for (const TurnCorrelation& c : turn) {
      EXPECT_NEAR(c.expansion, -1.0, 1e-12) << "step " << c.step;
      EXPECT_NEAR(c.contraction, 1.0, 1e-12) << "step " << c.step;
      EXPECT_NEAR(c.activation, -1.0, 1e-12) << "step " << c.step;
      EXPECT_FALSE(c.reached);
    }
  }
}

TEST(TurningAnalysis, ActivationRisesOnTheSideOfTheFood) {
  Scene s;
  const TurningAnalysis a = analyze_turning(s.sim, s.e.model, short_run());
  ASSERT_FALSE(a.instability);
  const int n = static_cast<int>(a.x.size());
  ASSERT_EQ(a.mean_activation[0].size(), static_cast<std::size_t>(n));
  // Each particle at the requested distance and angle from the centre of mass.
  double cx = 0, cy = 0;
  for (int i = 0; i < n; ++i) cx += a.x[i] / n, cy += a.y[i] / n;
  for (int k = 0; k < 3; ++k) {
    const double dx = a.food[k].x - cx, dy = a.food[k].y - cy;
    EXPECT_NEAR(std::hypot(dx, dy), 300.0, 1e-3);
    const double angle =
        std::atan2(a.heading_x * dy - a.heading_y * dx, a.heading_x * dx + a.heading_y * dy) * 180 /
        M_PI;
    EXPECT_NEAR(angle, k == 0 ? 0.0 : k == 1 ? 60.0 : -60.0, 1e-6);
  }
  // A cell's lateral position: positive on the left of the main axis.
  std::vector<double> lateral(n);
  for (int i = 0; i < n; ++i)
    lateral[i] = a.heading_x * (a.y[i] - cy) - a.heading_y * (a.x[i] - cx);
  // Moving the particle from the left to the front lowers the left side's activation.
  EXPECT_LT(spearman(a.change_to_front(FoodSide::kLeft), lateral), -0.8);
  EXPECT_GT(spearman(a.change_to_front(FoodSide::kRight), lateral), 0.8);
}

TEST(TurningAnalysis, CsvHasARowPerCellAndPerStep) {
  Scene s;
  const TurningAnalysis a = analyze_turning(s.sim, s.e.model, short_run());
  const std::string cells = activation_change_csv(a);
  const std::string turns = turn_correlation_csv(a);
  EXPECT_EQ(cells.substr(0, cells.find('\n')),
            "cell,x,y,front,left,right,front_minus_left,front_minus_right");
  EXPECT_EQ(std::count(cells.begin(), cells.end(), '\n'), 1 + 19);
  EXPECT_EQ(std::count(turns.begin(), turns.end(), '\n'), 1 + 2 * 200);
  EXPECT_NE(turns.find("\nleft,1,-1,1,-1,0\n"), std::string::npos) << turns.substr(0, 200);
}

// A shipped turner's GRN: a product whose concentration falls with the distance to the particle
// in both turns (more of it near the food) rises on the food's side, and one that rises with the
// distance falls there: the two measures, taken separately, agree in sign.
TEST(TurningAnalysis, ADiffusiveProductNearerTheFoodRisesOnItsSide) {
  const std::filesystem::path file(ANIMAT_SOURCE_DIR "/experiments/genomes/chemotactic_seed2.yaml");
  GenomeOrigin origin;
  const Genome g = parse_genome(read_file(file, 1 << 20), file.string(), &origin);
  std::string experiment_file;
  for (const auto& [k, v] : origin)
    if (k == "experiment") experiment_file = v;
  const Experiment e = read_experiment_file(file.parent_path() / experiment_file);
  const Components& c = first_party_components();
  BodySimulation sim(e.model, c.backend(e.backend, e), c.controller(e.scene.controller, e, g));
  sim.start_zygote();
  ASSERT_TRUE(sim.develop());
  TurningOptions o;
  o.free_steps = 2000;
  o.average_steps = 2000;
  const TurningAnalysis a = analyze_turning(sim, e.model, o);
  ASSERT_FALSE(a.instability);
  ASSERT_FALSE(a.products.empty());
  std::vector<char> on_outline(a.x.size(), 0);
  for (const int edge : a.topology.outline)
    on_outline[a.topology.springs[2 * edge]] = on_outline[a.topology.springs[2 * edge + 1]] = 1;
  EXPECT_EQ(a.inner_cells, std::count(on_outline.begin(), on_outline.end(), 0));
  int decided = 0;
  for (const ProductCorrelation& p : a.products) {
    if (a.inner_cells < 3) {
      EXPECT_TRUE(std::isnan(p.inner[0]) && std::isnan(p.side_inner));
    }
    if (!(std::abs(p.all[0]) > 0.9 && std::abs(p.all[1]) > 0.9 && p.all[0] * p.all[1] > 0))
      continue;
    ++decided;
    EXPECT_LT(p.side * p.all[0], 0.0) << "product row " << p.row;
  }
  EXPECT_GT(decided, 0);
  const std::string csv = product_correlation_csv(a);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "product_row,left_all,right_all,left_inner,right_inner,side,side_inner");
}

TEST(TurningAnalysis, AControllerWithoutProductsHasNoProductRows) {
  Scene s;
  const TurningAnalysis a = analyze_turning(s.sim, s.e.model, short_run());
  EXPECT_TRUE(a.products.empty());
  EXPECT_EQ(product_correlation_csv(a),
            "product_row,left_all,right_all,left_inner,right_inner,side,side_inner\n");
}

}  // namespace
}  // namespace animat
