// Every constant of the model (docs/model.md), one documented field each, with its unit.
// Units: lengths in model units (u), time in simulation steps, cell mass m = 1 unless changed.
// The YAML experiment layer fills these structs; the defaults are those of docs/model.md.
#pragma once

#include <cstdint>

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
  kCellBlocks,  // each cell's own 2x2 block only (the cheaper proposal): cheapest, but at large
                // h G it damps common motion wrongly and the result drifts with the sub-steps
  kCoupled,     // the full system, edges coupling their two ends: converges smoothly
};

struct DragSolveParams {
  DragImplicit mode = DragImplicit::kCoupled;
  double tolerance = 1e-6;  // relative residual at which conjugate gradients stop (README.md)
  int max_iterations = 30;  // cap on conjugate-gradient iterations per sub-step
};

// Settings of the Box2D backend (physics_box2d/), kept here so one config struct holds them all.
struct Box2dParams {
  // Box2D metres per model unit. Box2D's tolerances are tuned for bodies of 0.1-10 m
  // (b2_linearSlop = 0.005 m, b2_maxTranslation = 2 m per Step): at 0.1 a 100 u animat spans
  // 10 m and a cell may move up to 20 u per sub-step.
  double meters_per_unit = 0.1;
  // Box2D solver iterations per Step: more = stiffer joints, more cost. At the default springs
  // 3 velocity iterations reach the error of 8 (docs/benchmarks.md, work-precision) at half the
  // cost; 1 breaks mirror symmetry. The joints have open limits, so Box2D's position pass
  // returns at once for each of them: 0 position iterations give bit-identical results, 9 %
  // faster (BM_Box2dAdultStep/3/1/1 against /3/0/1).
  int velocity_iterations = 3;
  int position_iterations = 0;
  // Box2D Step calls per simulation step. Drag is an explicit force there (stable while
  // h d_N |v| / m stays small), so it needs more than the native solver's implicit drag.
  int substeps = 16;
  // Skip: cells are bodies without fixtures, point masses set directly (the model has no
  // contacts). Off, each body gets the usual circle fixture of radius r, of no density and
  // colliding with nothing, so the results stay the same and Box2D's broad phase runs: what
  // the skip saves (config key skips.box2d_point_masses).
  bool point_masses = true;
};

struct PhysicsParams {
  double cell_mass = 1.0;    // mass of a cell (mass units)
  double cell_radius = 8.0;  // u; a spring's developmental rest length is 2 r
  double spring_k = 0.5;  // Hooke stiffness (force / u); stiffer holds shape, needs more sub-steps
  double spring_c = 0.2;  // damping along the edge (force per u/step of relative velocity)
  double drag_tangential =
      0.005;  // d_T (force / (u * (u/step)^2)) on outline edges [paper: d_N = 200 d_T]
  double drag_normal = 1.0;  // d_N, same unit; larger gives more thrust and slower motion
  double dev_drag = 5.0;  // d_dev, intracellular drag during development only (force / (u/step)^2)
  double pressure_k = 0.5;     // k_p, chamber pressure per unit relative area deficit (force / u)
  double actuation_max = 0.2;  // A_max: L_rest = (1 + A_max (e1 + e2 - c1 - c2)) L0 [paper]
  Integrator integrator = Integrator::kSemiImplicitEuler;
  int substeps = 4;            // native sub-steps per simulation step (h = 1 / substeps steps)
  DragSolveParams drag_solve;  // semi-implicit Euler only
  Box2dParams box2d;           // Box2D backend only (its own sub-steps, scale and iterations)
};

// Bounds beyond which a simulation is stopped as unstable (evaluation marks the individual
// non-viable). They sit far above anything a stable body reaches.
struct GuardParams {
  double max_speed = 50.0;     // u/step, any cell
  double max_extent = 1000.0;  // u, any cell's distance from the centre of mass
};

struct DevelopmentParams {
  int steps = 2000;                 // development steps [default]
  int max_cells = 32;               // hard limit [paper]
  double division_threshold = 0.5;  // division when the output crosses it upward [default]
  // Reset the division output of mother and daughter to 0 after a division, so each divides
  // again only when its own output re-crosses the threshold (docs/model.md section 4).
  bool reset_division_output = true;
  double daughter_distance = 8.0;  // u, where the daughter is placed along the orientation (< 2 r)
  // Skip: while no cell divides and the Gabriel graph is unchanged, keep the outline and the
  // backend's scene instead of rebuilding them (config key skips.reuse_topology).
  bool reuse_topology = true;
  // Skip: development walks only the outer face of the graph (its outline), not the bounded
  // faces, which become chambers only at maturation (config key skips.chambers_only_in_adult).
  bool chambers_only_in_adult = true;
  MorphogenParams morphogens;
};

struct DiffusionParams {
  double rate =
      0.05;  // D: flux = D (c_j - c_i) per spring per step; stable while D * max degree < 0.5
  // Skip: the diffusion pass covers the diffusive products only, and a genome without any has
  // no pass; off, every product goes through it, the others at rate 0 (config key
  // skips.diffusive_products_only).
  bool diffusive_products_only = true;
};

// Skip: inputs that are 0 in the current phase (the morphogens after development, the food
// outside food tests) are left out of the GRN's weighted sums (config key skips.silent_inputs).
struct InputParams {
  bool skip_silent = true;
};

struct FoodParams {
  double range = 400.0;  // u: c_food = max(0, 1 - dist / range) [paper]
};

// The evaluation tests of docs/model.md section 10 and the viability checks of section 7.
struct TestsParams {
  int locomotion_steps = 10000;  // test 1: steps of free swimming, no food [paper]
  int heading_window = 50;       // steps: the main axis is the motion over the last ones [paper]
  int settle_steps = 100;        // viability (ii): no division in the last steps of development
                                 // [paper]
  // Viability (iii): some cell's expansion or contraction output must vary by more than this
  // (max - min over test 1) [default]; a body that never actuates cannot swim.
  double min_output_variation = 1e-3;
  // Viability [default, beyond the paper]: a body of fewer cells has no chamber and cannot
  // swim; without this, one-cell "bodies" pass (i)-(iii) and win on food placement alone.
  int min_cells = 3;
  // Tests 2-5: food particles placed off the main axis (left for tests 2, 3; right for 4, 5).
  int food_steps = 15000;            // steps: a food test ends here at the latest [paper]
  double food_angle_min_deg = 30.0;  // degrees off the main axis [paper]
  double food_angle_max_deg = 90.0;  // [paper]
  double food_distance_min = 200.0;  // u from the centre of mass [paper]
  double food_distance_max = 400.0;  // [paper]
  double food_radius = 8.0;          // u: reached when a cell's circle touches it [default]
};

// Eq. 1 of the paper: f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max)).
struct FitnessParams {
  double c_m = 80.0;       // u: displacement worth one test term [default]
  double c_f = 400.0;      // u [paper]
  double t_max = 15000.0;  // steps [paper]
  double s_r = 4.0;        // weight of reaching food fast [paper]
};

struct ModelParams {
  GrnParams grn;
  PhysicsParams physics;
  DevelopmentParams development;
  DiffusionParams diffusion;
  InputParams inputs;
  FoodParams food;
  GuardParams guard;
  TestsParams tests;
  FitnessParams fitness;
};

}  // namespace animat
