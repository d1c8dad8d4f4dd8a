// The chemotaxis assay: a prescribed body that turns toward the food signal by construction is
// judged chemotactic, the same body with its sensing cut is not, a still body neither swims nor
// is chemotactic; food never lands on the body; d_n is measured from the centre of mass.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "engine/evaluation/assay.h"
#include "engine/evaluation/evaluation_food.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"
#include "plugins/first_party.h"

namespace animat {
namespace {

// The pulsating swimmer of experiments/crossval_pulsating.yaml (pointed at +x, fast expansion,
// slow contraction) whose cells pulsate more the more food they sense than the body's mean
// (amplitude scaled by 1 + gain, clamped to [0, 2], with gain 1.5 on the nearest cell): the body
// yaws toward the food (with the opposite sign it turns away: measured). `sensing` false: it
// ignores the food input and swims straight.
class TowardFood final : public CellController {
 public:
  TowardFood(WaveformParams w, int max_cells, bool sensing, double gain)
      : w_(std::move(w)), act_(max_cells, 0.0), sensing_(sensing), gain_(gain) {}
  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<TowardFood>(*this);
  }
  void set_num_cells(int n) override { n_ = n; }
  void copy_cell(int, int) override {}
  void set_output(OutputRole, int, double) override {}
  void step(int step, const Eigen::MatrixXd& in, std::span<const Edge>) override {
    const auto food = in.row(static_cast<int>(InputRole::kFood)).head(n_);
    const double lo = food.minCoeff(), hi = food.maxCoeff(), mean = food.mean();
    const double w = waveform_value(w_, step, 0.0);
    for (int i = 0; i < n_; ++i) {
      const double rel = sensing_ && hi > lo ? (food[i] - mean) / (hi - lo) : 0.0;
      act_[i] = w * std::clamp(1.0 + gain_ * rel, 0.0, 2.0);
    }
  }
  double output(OutputRole role, int cell) const override {
    if (role == OutputRole::kExpansion) return std::max(0.0, act_[cell]);
    if (role == OutputRole::kContraction) return std::max(0.0, -act_[cell]);
    return 0.0;
  }

 private:
  WaveformParams w_;
  std::vector<double> act_;
  bool sensing_;
  double gain_;
  int n_ = 0;
};

// The first-party parts, plus the controllers "toward_food" and "toward_food_cut" (backend and
// task from the parts of the same scene under the waveform controller).
class TurnerParts final : public Parts {
 public:
  explicit TurnerParts(const Experiment& e) : e_(e) {
    Experiment waveform = e;
    waveform.scene.controller = "waveform";
    rest_ = first_party_components().parts(waveform);
  }
  std::unique_ptr<PhysicsBackend> backend() const override { return rest_->backend(); }
  std::unique_ptr<CellController> controller(const Genome&) const override {
    return std::make_unique<TowardFood>(e_.scene.waveform, e_.model.development.max_cells,
                                        e_.scene.controller == "toward_food", 1.5);
  }
  const TaskRules& task() const override { return rest_->task(); }

 private:
  Experiment e_;
  std::unique_ptr<const Parts> rest_;
};

class WithTurner final : public Components {
 public:
  std::unique_ptr<const Parts> parts(const Experiment& e) const override {
    if (e.scene.controller == "toward_food" || e.scene.controller == "toward_food_cut")
      return std::make_unique<TurnerParts>(e);
    return first_party_components().parts(e);
  }
};

Experiment swimmer_scene(const std::string& controller, double amplitude) {
  Experiment e;
  e.scene.start = SceneStart::kBody;
  e.scene.rows = {3, 3, 3, 2, 2, 1};
  e.scene.controller = controller;
  e.scene.waveform.period = 20;
  e.scene.waveform.rise_fraction = 0.15;
  e.scene.waveform.amplitude = amplitude;
  ModelParams& m = e.model;
  m.tests.locomotion_steps = 3000;
  m.tests.food_steps = 4000;
  m.tests.food_distance_min = 60;
  m.tests.food_distance_max = 100;
  m.food.range = 150;
  m.fitness.c_m = 20;
  m.fitness.c_f = 100;
  m.fitness.t_max = 4000;
  return e;
}

AssayParams small_assay() {
  AssayParams a;
  a.placements = 8;
  a.forage_tests = 2;
  return a;
}

TEST(Assay, ABodyThatTurnsTowardTheSignalIsChemotactic) {
  const WithTurner c;
  const Assay a = run_assay({}, swimmer_scene("toward_food", 0.5), c, 1, small_assay());
  EXPECT_TRUE(a.swims) << assay_report(a, small_assay());
  EXPECT_TRUE(a.chemotactic) << assay_report(a, small_assay());
  EXPECT_GT(a.sides[0].turning_signal, a.sides[0].turning_blind);
  EXPECT_GT(a.sides[1].turning_signal, a.sides[1].turning_blind);
  EXPECT_GT(a.forage_signal, a.forage_blind);
}

TEST(Assay, TheSameBodyWithItsSensingCutIsNot) {
  const WithTurner c;
  const Assay a = run_assay({}, swimmer_scene("toward_food_cut", 0.5), c, 1, small_assay());
  EXPECT_TRUE(a.swims) << assay_report(a, small_assay());
  EXPECT_FALSE(a.chemotactic) << assay_report(a, small_assay());
  for (const AssaySide& s : a.sides) EXPECT_EQ(s.reach_signal, s.reach_blind);
}

TEST(Assay, AStillBodyNeitherSwimsNorIsChemotactic) {
  const WithTurner c;
  Experiment e = swimmer_scene("toward_food", 0.5);
  e.scene.waveform.rise_fraction = 0.5;  // symmetric timing: pulsates in place
  e.scene.waveform.amplitude = 0.05;
  const Assay a = run_assay({}, e, c, 1, small_assay());
  EXPECT_FALSE(a.swims) << assay_report(a, small_assay());
  EXPECT_FALSE(a.chemotactic) << assay_report(a, small_assay());
  EXPECT_NE(assay_verdict_line(a).find("does not swim, not chemotactic"), std::string::npos);
}

TEST(Assay, ResultsDoNotDependOnTheThreadCount) {
  const WithTurner c;
  const Experiment e = swimmer_scene("toward_food", 0.5);
  omp_set_num_threads(1);
  const Assay one = run_assay({}, e, c, 1, small_assay());
  omp_set_num_threads(2);
  const Assay two = run_assay({}, e, c, 1, small_assay());
  EXPECT_EQ(assay_csv(one), assay_csv(two));
  EXPECT_EQ(one.forage_signal, two.forage_signal);
}

// d_n: a body at a known distance from the particle gets that distance from its centre of mass
// (not from its nearest cell's surface), and 0 once a cell touches the particle.
TEST(FoodTest, RemainingDistanceIsFromTheCentreOfMass) {
  const WithTurner c;
  Experiment e = swimmer_scene("toward_food", 0.0);  // amplitude 0: the body stays put
  BodySimulation sim(e.model, c.backend("native", e), c.controller("toward_food", e, {}));
  sim.start_adult(scene_body(e));
  const double cx = sim.state().x.mean(), cy = sim.state().y.mean();
  ModelParams p = e.model;
  p.tests.food_steps = 5;
  const FoodParticle far{cx + 130.0, cy};
  const FoodTestResult r = run_food_test(sim, far, p);
  EXPECT_FALSE(r.reached);
  EXPECT_NEAR(r.remaining, 130.0, 1e-6);
  const FoodParticle on_a_cell{sim.state().x[0], sim.state().y[0]};
  EXPECT_EQ(run_food_test(sim, on_a_cell, p).remaining, 0.0);
}

// No placement touches the body: a long line of cells with food drawn close to it.
TEST(FoodTest, NoPlacementTouchesTheBody) {
  Experiment e = swimmer_scene("toward_food", 0.0);
  e.scene.rows = std::vector<int>(16, 1);  // one cell a row: a line of 16 cells along +x
  e.model.tests.food_distance_min = 10;
  e.model.tests.food_distance_max = 200;
  e.model.tests.food_angle_min_deg = 0;
  const BodyState s = scene_body(e);
  Rng rng(7);
  int clear = 0;
  for (int k = 0; k < 500; ++k) {
    const FoodPlacement pl = place_food(s, 1.0, 0.0, k % 2 ? 1.0 : -1.0, e.model, rng);
    if (!pl.clear) continue;
    ++clear;
    EXPECT_FALSE(touches_food(s, pl.food, e.model)) << k;
  }
  EXPECT_GT(clear, 400);
  // Food that can only land on the body: every draw touches it, and the test is worthless.
  e.model.tests.food_distance_max = 12;
  e.model.tests.food_distance_min = 0;
  e.model.tests.food_angle_max_deg = 1;
  EXPECT_FALSE(place_food(s, 1.0, 0.0, 1.0, e.model, rng).clear);
}

}  // namespace
}  // namespace animat
