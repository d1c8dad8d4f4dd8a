// The chemotaxis assay of a genome: does its body swim, and does it reach food more often
// when it senses the food than when it swims blind? The held-out counterpart of the GA's
// evaluation: new food placements from a seed stream of its own, each run with the signal and
// with the food input held at 0 (the control for food that lies ahead by chance), and a
// foraging run in which particle after particle is placed without resetting the body.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/behaviour_class.h"
#include "engine/evaluation/body_shape.h"
#include "engine/evaluation/components.h"
#include "engine/evaluation/evaluation_result.h"
#include "genome/genome.h"

namespace animat {

struct AssayParams {
  int placements = 40;          // held-out food placements, half left and half right
  std::uint64_t seed = 1;       // the placements' seed (a stream disjoint from evolution's)
  double min_reach = 0.5;       // chemotactic: on each side, reached with the signal at least this
  double min_advantage = 0.25;  // and at least this much more often than blind
  double min_travel = 1.0;      // and a median travel to the food of this many body lengths
  // The paper's geometry: food 2-4 body lengths from the centre of mass, 30-90 degrees off the
  // main axis. experiment_geometry: the experiment's tests.food_* ranges instead.
  double min_lengths = 2.0, max_lengths = 4.0;
  double angle_min_deg = 30.0, angle_max_deg = 90.0;
  bool experiment_geometry = false;
  int kept_paths = 0;          // the first this many placements keep their paths (for pictures)
  int forage_tests = 4;        // the foraging run lasts this many times tests.food_steps
  int behaviour_steps = 1000;  // steps of free swimming after test 1 that are classified
  // Called by the assay's first thread between units of work (each run, each foraging food
  // test): an exception from it stops the assay and leaves run_assay (Ctrl-C from Python).
  std::function<void()> checkpoint;
};

// One food test of the assay, with or without the signal.
struct AssayRun {
  bool reached = false;
  int steps = 0;                // until the touch, or the whole test
  double final_distance = 0.0;  // u, centre of mass to the particle at the touch or the end
  double closed = 0.0;          // distance closed: (initial - final) / initial distance
  double path = 0.0;            // u, length of the centre of mass's path
  double travel = 0.0;          // u, straight distance from the start to the end of that path
  // degrees: the angle between the body's heading and the bearing to the food at placement,
  // minus that angle at the touch or the end (positive: the body turned toward the food).
  double turn_deg = 0.0;
  // Kept for the first AssayParams::kept_paths placements only: the centre of mass after every
  // step (u), and the cells at the touch or the end.
  std::vector<std::array<double, 2>> path_points;
  std::vector<double> end_x, end_y;
};

struct AssayPlacement {
  int side = 1;            // +1 left, -1 right of the main axis
  double angle_deg = 0.0;  // off the main axis, toward `side`
  double distance = 0.0;   // u, from the centre of mass
  bool clear = true;       // false: every draw touched the body (scored as not reached)
  AssayRun signal, blind;
};

// Per side, with the signal and blind: reach rate and means over the placements.
struct AssaySide {
  int placements = 0;
  double reach_signal = 0.0, reach_blind = 0.0;    // fraction of placements reached
  double final_signal = 0.0, final_blind = 0.0;    // u, final centre-of-mass distance
  double closed_signal = 0.0, closed_blind = 0.0;  // distance closed
  double path_signal = 0.0, path_blind = 0.0;      // u, centre-of-mass path length
  double turn_signal = 0.0, turn_blind = 0.0;      // degrees, turn toward the food
  double travel_reached = 0.0;  // u, median travel over the placements reached with the signal
};

struct Assay {
  Evaluation evaluation;  // the score card: the GA's evaluation under its seed
  std::array<double, 1 + kNumFoodTests> terms{};  // Eq. 1: d / c_m, then each test's term
  int food_tests = 0;                             // food tests of the task (0: locomotion)
  // u, the adult's largest extent along its principal axis at the end of test 1, cells whole
  double body_length = 0.0;
  BodyShape shape;                                // the body as grown, at maturation
  double distance_min = 0.0, distance_max = 0.0;  // u, where the placements were drawn
  double angle_min_deg = 0.0, angle_max_deg = 0.0;
  double food_range = 0.0;                    // u, the signal's range (food.range)
  double food_radius = 0.0;                   // u
  double cell_radius = 0.0;                   // u
  std::vector<double> start_x, start_y;       // u, the cells at the end of test 1
  std::array<double, 2> start_heading{1, 0};  // its principal axis, oriented by its motion
  std::vector<std::array<double, 2>> foods;   // u, each placement's particle
  std::vector<AssayPlacement> placements;
  std::array<AssaySide, 2> sides;           // left, right
  int forage_signal = 0, forage_blind = 0;  // particles reached in the foraging run
  int forage_steps = 0;
  BehaviourClass behaviour;  // of free swimming after test 1
  bool swims = false;        // test-1 displacement of at least one body length
  bool chemotactic = false;
  std::string verdict;  // "swims, chemotactic", "does not swim", ...
};

// Runs the assay of `genome` under `e` (its score card under `eval_seed`). Viability failures
// give a verdict of their own with no placements. Results do not depend on the thread count.
// Chemotactic: on each side, reached with the signal at least min_reach, min_advantage more
// often than blind, and a median travel on those reached of at least min_travel body lengths.
Assay run_assay(const Genome& genome, const Experiment& e, const Components& c,
                std::uint64_t eval_seed, const AssayParams& a);

// The verdict line: "verdict: ..." with the reach rates it rests on.
std::string assay_verdict_line(const Assay& a);
// The whole report: score card, per-side table, foraging, verdict.
std::string assay_report(const Assay& a, const AssayParams& p);
// One row per placement.
std::string assay_csv(const Assay& a);

}  // namespace animat
