// Every constant of the model (docs/model.md), with its unit. Units: lengths in model units (u),
// time in simulation steps, cell mass m = 1 unless changed.
//
// Each struct's describe() is the one description of its fields: the key of each (its path in
// a YAML experiment, the field's path in the struct with "model." left out), its unit, meaning
// and range. The configuration schema reads experiments through it and `animat config
// --defaults` prints it (engine/config/config_schema.h); the defaults are the initialisers.
#pragma once

#include <cstdint>

#include "engine/model/perturbation_params.h"
#include "engine/model/sense_morphogens.h"
#include "genome/grn_params.h"

namespace animat {

enum class Integrator : std::uint8_t {
  kSemiImplicitEuler,  // first order; quadratic drag linearised implicitly (stable at large drag)
  kVelocityVerlet,     // second order; velocity-dependent forces use an Euler velocity predictor
  kRk4,                // fourth order on smooth forces; four force evaluations per sub-step
};

// How the semi-implicit Euler step treats the drags' Jacobian G (native backend).
enum class DragImplicit : std::uint8_t {
  kCellBlocks,  // each cell's own 2x2 block only: cheapest, but at large h G it damps common
                // motion wrongly and the result drifts with the sub-steps
  kCoupled,     // the full system, edges coupling their two ends: converges smoothly
};

struct DragSolveParams {
  DragImplicit mode = DragImplicit::kCoupled;
  double tolerance = 1e-6;
  int max_iterations = 30;

  template <typename Keys>
  void describe(Keys& k) {
    k.choice("mode", mode, {"cell_blocks", "coupled"},
             "semi-implicit drag: cell_blocks (cheapest) or coupled (converges smoothly)");
    k("tolerance", tolerance, "",
      "no effect (the coupled drag solve is exact); kept for older files", 1e-16, 1);
    k("max_iterations", max_iterations, "", "no effect (the coupled drag solve is exact)", 1,
      10000);
  }
};

// Settings of the Box2D backend (physics_box2d/), kept here so one config struct holds them all.
struct Box2dParams {
  // Box2D's tolerances are tuned for bodies of 0.1-10 m (b2_linearSlop = 0.005 m,
  // b2_maxTranslation = 2 m per Step): at 0.1 m/u a 100 u animat spans 10 m and a cell may move
  // up to 20 u per sub-step.
  double meters_per_unit = 0.1;
  // At the default springs 3 velocity iterations reach the error of 8 (docs/benchmarks.md,
  // work-precision) at half the cost; 1 breaks mirror symmetry. The joints have open limits, so
  // Box2D's position pass returns at once for each of them: 0 position iterations give
  // bit-identical results, 9 % faster (BM_Box2dAdultStep/3/1/1 against /3/0/1).
  int velocity_iterations = 3;
  int position_iterations = 0;
  // Drag is an explicit force in Box2D (stable while h d_N |v| / m stays small), so it needs
  // more sub-steps than the native solver's implicit drag.
  int substeps = 16;

  template <typename Keys>
  void describe(Keys& k) {
    k("meters_per_unit", meters_per_unit, "m / u",
      "scale to Box2D metres, chosen for b2_linearSlop and b2_maxTranslation", 1e-6, 1e3);
    k("velocity_iterations", velocity_iterations, "", "Box2D velocity iterations per Step", 1,
      1000);
    k("position_iterations", position_iterations, "", "Box2D position iterations per Step", 0,
      1000);
    k("substeps", substeps, "",
      "Box2D Steps per step (drag is explicit there: needs more than native)", 1, 4096);
  }
};

struct PhysicsParams {
  double cell_mass = 1.0;
  double cell_radius = 8.0;
  double spring_k = 0.5;
  double spring_c = 0.2;
  double drag_tangential = 0.005;
  double drag_normal = 1.0;
  double dev_drag = 5.0;
  double pressure_k = 0.5;
  double actuation_max = 0.2;
  Integrator integrator = Integrator::kSemiImplicitEuler;
  // The cheapest setting whose evolved champions keep their converged fitness (RK4, 32
  // sub-steps) within 1 % on average and their assay verdict (docs/benchmarks.md, "The sub-step
  // rule"): 0.55 % at 3, 1.01 % at 4, 2.7 % at 2 over ten champions.
  int substeps = 3;
  // Development's stiff transients (a daughter pushed out of its mother, springs appearing)
  // need more: docs/benchmarks.md, "The sub-step rule", development. It costs little, since
  // development is a small share of an evaluation's steps.
  int development_substeps = 6;
  DragSolveParams drag_solve;  // semi-implicit Euler only
  Box2dParams box2d;           // Box2D backend only
  // Food tests stepped side by side as the lanes of one batch (native backend). Any value gives
  // the same results to the bit, so it is a setting of the run (animat evolve --batch-lanes),
  // not a key of the experiment, and leaves the experiment's hash alone (docs/batching.md).
  int batch_lanes = 4;

  template <typename Keys>
  void describe(Keys& k) {
    k("cell_mass", cell_mass, "mass", "mass of a cell", 1e-9);
    k("cell_radius", cell_radius, "u", "cell radius; a developing spring's rest length is 2 r",
      1e-9);
    k("spring_k", spring_k, "force / u",
      "spring stiffness; stiffer holds shape but needs more sub-steps", 0);
    k("spring_c", spring_c, "force / (u/step)", "spring damping along the edge", 0);
    k("drag_tangential", drag_tangential, "force / (u (u/step)^2)",
      "d_T, fluid drag along outline edges [paper: d_N = 200 d_T]", 0);
    k("drag_normal", drag_normal, "force / (u (u/step)^2)",
      "d_N, fluid drag across outline edges; larger = more thrust, slower motion", 0);
    k("dev_drag", dev_drag, "force / (u/step)^2", "intracellular drag during development only", 0);
    k("pressure_k", pressure_k, "force / u", "chamber pressure per unit relative area deficit", 0);
    k("actuation_max", actuation_max, "",
      "A_max: L_rest = (1 + A_max (e1 + e2 - c1 - c2)) L0 [paper]", 0, 0.25);
    k.choice("integrator", integrator, {"semi_implicit_euler", "velocity_verlet", "rk4"},
             "native time integrator");
    k("substeps", substeps, "", "native integration sub-steps per step (h = 1 / substeps)", 1,
      4096);
    k("development_substeps", development_substeps, "",
      "native integration sub-steps per step during development", 1, 4096);
    k.section("drag_solve", drag_solve);
    k.section("box2d", box2d, "Box2D backend only");
  }
};

// Bounds beyond which a simulation is stopped as unstable (evaluation marks the individual
// non-viable). They sit far above anything a stable body reaches.
struct GuardParams {
  double max_speed = 50.0;
  double max_extent = 1000.0;

  template <typename Keys>
  void describe(Keys& k) {
    k("max_speed", max_speed, "u/step", "any cell faster than this", 1e-9);
    k("max_extent", max_extent, "u", "any cell farther than this from the centre of mass", 1e-9);
  }
};

struct DevelopmentParams {
  int steps = 2000;
  int max_cells = 32;
  double division_threshold = 0.5;
  // Each divides again only when its own output re-crosses the threshold (docs/model.md
  // section 4).
  bool reset_division_output = true;
  double daughter_distance = 8.0;
  // The turn at division is rotation_max (c_rotL - c_rotR); 180 deg is the rule files written
  // before the key mean (docs/model.md section 4).
  double rotation_max_deg = 180.0;
  // The daughter is placed off the mother's orientation by an angle uniform in +-jitter, drawn
  // from jitter_seed and the index the daughter gets (the same for every genome).
  double placement_jitter_deg = 0.0;
  int jitter_seed = 0;
  MorphogenParams morphogens;

  template <typename Keys>
  void describe(Keys& k) {
    k("steps", steps, "steps", "development steps before maturation", 0, 1000000);
    k("max_cells", max_cells, "cells", "hard cell limit [paper: 32]", 1, 32);
    k("division_threshold", division_threshold, "",
      "a cell divides when its division output crosses this upward", 0, 1);
    k("reset_division_output", reset_division_output, "",
      "reset mother's and daughter's division output to 0 after a division");
    k("daughter_distance", daughter_distance, "u",
      "where the daughter is placed along the orientation (< 2 r)", 1e-9);
    k.added("rotation_max_deg", rotation_max_deg, 180.0, "deg",
            "the mother turns by this times (rotate_left - rotate_right) at division; at 180 "
            "saturated or equal outputs turn 0 or 180 deg, keeping a line a line",
            0, 360);
    k.added("placement_jitter_deg", placement_jitter_deg, 0.0, "deg",
            "the daughter is placed off the mother's orientation by a seeded angle in "
            "+-this (0: on it)",
            0, 180);
    k.added("jitter_seed", jitter_seed, 0, "",
            "seed of the placement jitter (with the daughter's index; the same for every genome)",
            0, 2147483647);
    k.section("morphogens", morphogens);
  }
};

struct DiffusionParams {
  double rate = 0.05;

  template <typename Keys>
  void describe(Keys& k) {
    k("rate", rate, "1 / step",
      "D: flux D (c_j - c_i) per spring; stable while D * max degree < 0.5", 0, 0.5);
  }
};

struct FoodParams {
  double range = 400.0;

  template <typename Keys>
  void describe(Keys& k) {
    k("range", range, "u", "c_food = max(0, 1 - distance / range) [paper]", 1e-9);
  }
};

// The evaluation tests of docs/model.md section 10 and the viability checks of section 11.
// Tests 2-5 place a food particle off the main axis (left for tests 2, 3; right for 4, 5).
struct TestsParams {
  int locomotion_steps = 10000;
  int heading_window = 50;
  int settle_steps = 100;
  // A body that never actuates cannot swim [default].
  double min_output_variation = 1e-3;
  // (iii) counts over the last part of test 1 only: "vary during locomotion" [paper], so a body
  // that relaxes once after maturation and then stops actuating fails [default: measured in
  // docs/reproduction.md].
  double actuation_window = 0.25;
  // [default, beyond the paper]: without it one-cell "bodies" pass (i)-(iii) and win on food
  // placement alone.
  int min_cells = 3;
  int food_steps = 15000;
  double food_angle_min_deg = 30.0;
  double food_angle_max_deg = 90.0;
  double food_distance_min = 200.0;
  double food_distance_max = 400.0;
  double food_radius = 8.0;

  template <typename Keys>
  void describe(Keys& k) {
    k("locomotion_steps", locomotion_steps, "steps", "test 1: free swimming without food [paper]",
      1, 10000000);
    k("heading_window", heading_window, "steps",
      "the main axis is the direction of motion over these last steps [paper]", 1, 10000000);
    k("settle_steps", settle_steps, "steps",
      "viability (ii): no division in these last steps of development [paper]", 0, 10000000);
    k("min_output_variation", min_output_variation, "",
      "viability (iii): some cell's expansion or contraction varies more than this", 0, 1);
    k("actuation_window", actuation_window, "of test 1",
      "viability (iii) is checked over this last share of test 1 (1: all of it)", 1e-9, 1);
    k("min_cells", min_cells, "cells",
      "viability: bodies with fewer cells are not viable (below 3 nothing swims)", 1, 32);
    k("food_steps", food_steps, "steps", "tests 2-5 end here at the latest [paper]", 1, 10000000);
    k("food_angle_min_deg", food_angle_min_deg, "degrees",
      "food at least this far off the main axis", 0, 180);
    k("food_angle_max_deg", food_angle_max_deg, "degrees", "and at most this far [paper: 30-90]", 0,
      180);
    k("food_distance_min", food_distance_min, "u", "food distance from the centre of mass, from",
      0);
    k("food_distance_max", food_distance_max, "u", "to [paper: 200-400]", 0);
    k("food_radius", food_radius, "u", "reached when a cell's circle touches a particle this big",
      0);
  }
};

// Eq. 1 of the paper: f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max)).
struct FitnessParams {
  double c_m = 80.0;
  double c_f = 400.0;
  double t_max = 15000.0;
  double s_r = 4.0;
  // Off, Eq. 1 as the paper writes it. On, d / c_m counts at most 1 + s_r, what one food test
  // reached at once is worth, so speed alone cannot outscore reaching food [default: off].
  bool cap_locomotion = false;

  template <typename Keys>
  void describe(Keys& k) {
    k("c_m", c_m, "u", "displacement worth one test term", 1e-9);
    k("c_f", c_f, "u", "[paper: 400]", 1e-9);
    k("t_max", t_max, "steps", "[paper: 15000]", 1e-9);
    k("s_r", s_r, "", "weight of reaching food fast [paper: 4]", 0);
    k("cap_locomotion", cap_locomotion, "",
      "chemotaxis task: d / c_m counts at most 1 + s_r, the worth of one reached food test "
      "(off: Eq. 1 [paper])");
  }
};

// Work skipped because a scene does not need it; each switch exists to measure what it saves
// (docs/benchmarks.md) and is shown there not to change results.
struct SkipParams {
  bool prune_grn = true;
  bool stop_at_food = true;
  bool viability_early_out = true;
  bool actuation_precheck = true;  // with viability_early_out
  bool reuse_topology = true;
  bool chambers_only_in_adult = true;
  bool silent_inputs = true;
  bool diffusive_products_only = true;
  // Off, each Box2D body gets the usual circle fixture of radius r, of no density and colliding
  // with nothing: the results stay the same and Box2D's broad phase runs.
  bool box2d_point_masses = true;

  template <typename Keys>
  void describe(Keys& k) {
    k("prune_grn", prune_grn, "", "leave out GRN products that cannot reach an output");
    k("stop_at_food", stop_at_food, "", "end a food test when the particle is reached");
    k("viability_early_out", viability_early_out, "",
      "stop evaluating at the first failed viability check");
    k("actuation_precheck", actuation_precheck, "",
      "decide viability (iii) from the controller alone before test 1 (its inputs do not depend "
      "on the physics), so a body that never actuates is not simulated");
    k("reuse_topology", reuse_topology, "",
      "in development, rebuild outline and backend scene only when the Gabriel graph changes");
    k("chambers_only_in_adult", chambers_only_in_adult, "",
      "in development, walk only the outer face (outline), not the future chambers");
    k("silent_inputs", silent_inputs, "",
      "leave inputs that are 0 in this phase (morphogens in the adult, food without a particle) "
      "out of the GRN's sums");
    k("diffusive_products_only", diffusive_products_only, "",
      "diffuse only the diffusive products, none at all without any (off: every product, the "
      "others at rate 0)");
    k("box2d_point_masses", box2d_point_masses, "",
      "Box2D cells are bodies without fixtures (off: circle fixtures that collide with nothing)");
  }
};

struct ModelParams {
  GrnParams grn;
  PhysicsParams physics;
  DevelopmentParams development;
  DiffusionParams diffusion;
  FoodParams food;
  GuardParams guard;
  TestsParams tests;
  FitnessParams fitness;
  SkipParams skips;
  PerturbationParams perturbation;

  // The model's sections, each at the top level of an experiment. The skips are described by
  // the experiment, after the GA, where a file keeps them.
  template <typename Keys>
  void describe(Keys& k) {
    k.section("physics", physics, "physics of the body (docs/model.md sections 3-9)");
    k.section("grn", grn, "gene regulatory network (docs/model.md section 2)");
    k.section("development", development, "growth from one cell (docs/model.md section 4)");
    k.section("diffusion", diffusion);
    k.section("food", food);
    k.section("tests", tests,
              "evaluation tests (docs/model.md section 10) and viability (section 11)");
    k.section("fitness", fitness,
              "Eq. 1: f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max))");
    k.section("guard", guard, "bounds that stop an unstable simulation (non-viable individual)");
    k.section("perturbation", perturbation,
              "perturbations of the adult in the food tests (off by default): sensing, exchange, "
              "damage, noise");
  }
};

}  // namespace animat
