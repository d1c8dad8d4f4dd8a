// The chemotaxis assay of a genome: does its body swim, and does it reach food more often
// when it senses the food than when it swims blind? The held-out counterpart of the GA's
// evaluation: new food placements from a seed stream of its own, each run with the signal and
// with the food input held at 0 (the control for food that lies ahead by chance), and a
// foraging run in which particle after particle is placed without resetting the body.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/config/experiment.h"
#include "engine/evaluation/behaviour_class.h"
#include "engine/evaluation/components.h"
#include "engine/evaluation/evaluation_result.h"
#include "genome/genome.h"

namespace animat {

struct AssayParams {
  int placements = 40;          // held-out food placements, half left and half right
  std::uint64_t seed = 1;       // the placements' seed (a stream disjoint from evolution's)
  double min_reach = 0.5;       // chemotactic: on each side, reached with the signal at least this
  double min_advantage = 0.25;  // and at least this much more often than blind
  int forage_tests = 4;         // the foraging run lasts this many times tests.food_steps
  int behaviour_steps = 1000;   // steps of free swimming after test 1 that are classified
};

// One food test of the assay, with or without the signal.
struct AssayRun {
  bool reached = false;
  int steps = 0;                // until the touch, or the whole test
  double final_distance = 0.0;  // u, centre of mass to the particle at the end (0 if reached)
  double turning_deg = 0.0;     // heading change toward the food's side over the first half
};

struct AssayPlacement {
  int side = 1;            // +1 left, -1 right of the main axis
  double angle_deg = 0.0;  // off the main axis, toward `side`
  double distance = 0.0;   // u, from the centre of mass
  bool clear = true;       // false: every draw touched the body (scored as not reached)
  AssayRun signal, blind;
};

struct AssaySide {
  int placements = 0;
  double reach_signal = 0.0, reach_blind = 0.0;      // fraction of placements reached
  double final_signal = 0.0, final_blind = 0.0;      // u, mean final centre-of-mass distance
  double turning_signal = 0.0, turning_blind = 0.0;  // degrees, mean turning index
};

struct Assay {
  Evaluation evaluation;  // the score card: the GA's evaluation under its seed
  std::array<double, 1 + kNumFoodTests> terms{};  // Eq. 1: d / c_m, then each test's term
  int food_tests = 0;                             // food tests of the task (0: locomotion)
  double body_length = 0.0;  // u, largest extent of the body at the end of test 1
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
Assay run_assay(const Genome& genome, const Experiment& e, const Components& c,
                std::uint64_t eval_seed, const AssayParams& a);

// The verdict line: "verdict: ..." with the reach rates it rests on.
std::string assay_verdict_line(const Assay& a);
// The whole report: score card, per-side table, foraging, verdict.
std::string assay_report(const Assay& a, const AssayParams& p);
// One row per placement.
std::string assay_csv(const Assay& a);

}  // namespace animat
