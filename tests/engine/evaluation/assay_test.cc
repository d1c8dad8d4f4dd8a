// The chemotaxis assay: a prescribed body that turns toward the food signal by construction is
// judged chemotactic with food at the paper's 2-4 body lengths, the same body with its sensing
// cut is not, an evolved spinner that sweeps nearby food is not, a still body neither swims nor
// is chemotactic; food never lands on the body; d_n is measured from the centre of mass.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "engine/evaluation/assay.h"
#include "engine/evaluation/evaluation_food.h"
#include "engine/evaluation/evaluator.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/view/trajectory_svg.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"
#include "tests/engine/evaluation/prescribed_bodies.h"

namespace animat {
namespace {

using testing::TowardFood;
using testing::WithPrescribed;

// "toward_food" and "toward_food_cut": the turner with and without sensing.
WithPrescribed turner_components() {
  return WithPrescribed({
      {"toward_food",
       [](const Experiment& e) {
         return std::make_unique<TowardFood>(e.scene.waveform, e.model.development.max_cells, true,
                                             1.5);
       }},
      {"toward_food_cut",
       [](const Experiment& e) {
         return std::make_unique<TowardFood>(e.scene.waveform, e.model.development.max_cells, false,
                                             1.5);
       }},
  });
}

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

// The paper's geometry: food 2-4 body lengths away, its signal reaching that far, tests long
// enough for the swimmer to get there.
Experiment far_scene(const std::string& controller) {
  Experiment e = swimmer_scene(controller, 0.5);
  e.model.food.range = 600;
  e.model.tests.food_steps = 8000;
  e.model.fitness.t_max = 8000;
  return e;
}

TEST(Assay, ABodyThatTurnsTowardTheSignalIsChemotacticAtThePapersDistances) {
  const WithPrescribed c = turner_components();
  const AssayParams ap = small_assay();
  const Assay a = run_assay({}, far_scene("toward_food"), c, 1, ap);
  const std::string report = assay_report(a, ap);
  EXPECT_TRUE(a.swims) << report;
  EXPECT_TRUE(a.chemotactic) << report;
  for (const AssayPlacement& pl : a.placements) {
    EXPECT_GE(pl.distance, 2.0 * a.body_length - 1e-9);
    EXPECT_LE(pl.distance, 4.0 * a.body_length + 1e-9);
    EXPECT_GE(pl.angle_deg, 30.0 - 1e-9);
    EXPECT_LE(pl.angle_deg, 90.0 + 1e-9);
  }
  for (const AssaySide& side : a.sides) {
    EXPECT_GT(side.turn_signal, side.turn_blind) << report;
    EXPECT_GT(side.turn_signal, 20.0) << report;
    EXPECT_GT(side.closed_signal, side.closed_blind) << report;
    EXPECT_GE(side.travel_reached, a.body_length) << report;
  }
  EXPECT_GT(a.forage_signal, a.forage_blind);
}

TEST(Assay, TheSameBodyWithItsSensingCutIsNot) {
  const WithPrescribed c = turner_components();
  const Assay a = run_assay({}, far_scene("toward_food_cut"), c, 1, small_assay());
  EXPECT_TRUE(a.swims) << assay_report(a, small_assay());
  EXPECT_FALSE(a.chemotactic) << assay_report(a, small_assay());
  for (const AssaySide& s : a.sides) EXPECT_EQ(s.reach_signal, s.reach_blind);
}

// The seed-8 champion of experiments/chemotaxis_small.yaml spins in place and sweeps food
// that lies within a body length: there it reaches the particle nearly always with the signal
// and rarely blind, which reach rates alone call chemotactic; it never travels a body length to
// the food, and at the paper's distances it reaches nothing.
TEST(Assay, ASpinnerThatSweepsNearbyFoodIsNotChemotactic) {
  const Experiment e = read_experiment_file(ANIMAT_SOURCE_DIR "/experiments/chemotaxis_small.yaml");
  const Genome spinner =
      read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/spinner_seed8.yaml");
  const std::uint64_t eval_seed = 10203064482754906329ull;  // the file's evaluation_seed
  AssayParams near;
  near.placements = 20;
  near.forage_tests = 1;
  near.experiment_geometry = true;
  const Assay swept = run_assay(spinner, e, first_party_components(), eval_seed, near);
  const std::string report = assay_report(swept, near);
  EXPECT_FALSE(swept.swims) << report;
  for (const AssaySide& side : swept.sides) {
    EXPECT_GE(side.reach_signal, near.min_reach) << report;
    EXPECT_GE(side.reach_signal - side.reach_blind, near.min_advantage) << report;
    EXPECT_LT(side.travel_reached, 0.5 * swept.body_length) << report;
  }
  EXPECT_FALSE(swept.chemotactic) << report;
  AssayParams far = near;
  far.experiment_geometry = false;
  const Assay at_paper = run_assay(spinner, e, first_party_components(), eval_seed, far);
  EXPECT_FALSE(at_paper.chemotactic) << assay_report(at_paper, far);
  for (const AssaySide& side : at_paper.sides) EXPECT_EQ(side.reach_signal, 0.0);
}

TEST(Assay, AStillBodyNeitherSwimsNorIsChemotactic) {
  const WithPrescribed c = turner_components();
  Experiment e = swimmer_scene("toward_food", 0.5);
  e.scene.waveform.rise_fraction = 0.5;  // symmetric timing: pulsates in place
  e.scene.waveform.amplitude = 0.05;
  const Assay a = run_assay({}, e, c, 1, small_assay());
  EXPECT_FALSE(a.swims) << assay_report(a, small_assay());
  EXPECT_FALSE(a.chemotactic) << assay_report(a, small_assay());
  EXPECT_NE(assay_verdict_line(a).find("does not swim, not chemotactic"), std::string::npos);
}

// The first kept_paths placements keep their centre-of-mass paths (one point a step and the
// start), and the pictures draw each run: path, particle, signal range, scale bar.
TEST(Assay, KeptPathsAreDrawnAsTrajectories) {
  const WithPrescribed c = turner_components();
  AssayParams ap = small_assay();
  ap.kept_paths = 2;
  const Assay a = run_assay({}, far_scene("toward_food"), c, 1, ap);
  for (int k = 0; k < ap.placements; ++k) {
    const AssayPlacement& pl = a.placements[k];
    for (const AssayRun* r : {&pl.signal, &pl.blind}) {
      if (k < ap.kept_paths) {
        EXPECT_EQ(r->path_points.size(), static_cast<std::size_t>(r->steps) + 1) << k;
        EXPECT_EQ(r->end_x.size(), a.start_x.size()) << k;
      } else {
        EXPECT_TRUE(r->path_points.empty()) << k;
      }
    }
  }
  const TrajectoryRun runs[] = {{&a, 0, true}, {&a, 0, false}, {&a, 1, true}, {&a, 1, false}};
  const std::string svg = trajectory_svg(runs);
  std::size_t lines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos;
       at = svg.find("<polyline", at + 1))
    ++lines;
  EXPECT_EQ(lines, 4u);
  EXPECT_NE(svg.find("stroke-dasharray"), std::string::npos);  // the signal's reach
  EXPECT_NE(svg.find(" u</text>"), std::string::npos);         // the scale bar
  EXPECT_NE(svg.find("left"), std::string::npos);
  const TrajectoryRun unkept[] = {{&a, 2, true}};
  EXPECT_THROW(trajectory_svg(unkept), std::invalid_argument);
}

TEST(Assay, ResultsDoNotDependOnTheThreadCount) {
  const WithPrescribed c = turner_components();
  const Experiment e = far_scene("toward_food");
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
  const WithPrescribed c = turner_components();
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
