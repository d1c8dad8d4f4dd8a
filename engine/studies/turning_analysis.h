// The paper's two analyses of how an animat turns toward food (section 4, Figs 7 and 8):
// after free swimming, the same state is run with a food particle in front, to the left and to
// the right of the main axis.
//  - Fig 7: the average activation (expansion - contraction) of each cell over the run, and its
//    change when the particle moves from the left or the right to the front.
//  - Fig 8: at every step of a turn, Spearman's rank correlation over the cells between each
//    cell's expansion, contraction and activation and its distance to the particle.
//  - Beyond the paper, which diffusive products carry the signal: the same correlation for each
//    diffusive product of a GRN, over all cells and over the cells off the outline (those that
//    do not sense under perturbation.sensing: surface).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/body/body_simulation.h"
#include "engine/view/replay_recorder.h"

namespace animat {

struct TurningOptions {
  int free_steps = 10000;       // steps of swimming without food first [paper]
  int average_steps = 5000;     // steps averaged with each particle [paper]
  double distance = 300.0;      // u from the centre of mass [default: middle of the tests' range]
  double angle_deg = 60.0;      // left and right of the main axis [paper]
  std::uint64_t eval_seed = 0;  // the evaluation's seed: perturbation.redraw's draws
};

enum class FoodSide { kFront, kLeft, kRight };
inline constexpr std::array<FoodSide, 3> kFoodSides{FoodSide::kFront, FoodSide::kLeft,
                                                    FoodSide::kRight};
std::string_view food_side_name(FoodSide s);

// Spearman correlations over the cells at one step of a run with food: the outputs of the step
// against the distances the cells sensed the particle from.
struct TurnCorrelation {
  int step = 0;
  double expansion = 0.0, contraction = 0.0, activation = 0.0;  // NaN when a side is constant
  bool reached = false;                                         // a cell touches the particle
};

// One diffusive product: the mean over the steps of the left and right runs (kLeft - 1,
// kRight - 1) of Spearman's correlation between its concentration and the distance to the
// particle (negative: more of it nearer the food). NaN where it was constant at every step.
// side: Spearman's correlation over the cells between the product's mean concentration with
// the particle on the left minus on the right and the cell's place across the main axis
// (positive to the left): +1 when it rises on the side of the food.
struct ProductCorrelation {
  int row = 0;  // the GRN's row of kept products (the replay's "product" channels, in order)
  std::array<double, 2> all{}, inner{};  // over every cell; over the cells off the outline
  double side = 0.0, side_inner = 0.0;
};

struct TurningAnalysis {
  // The body at the end of free swimming, the main axis, and where each particle was put.
  std::vector<float> x, y;
  ReplayTopology topology;
  double heading_x = 1.0, heading_y = 0.0;
  std::array<FoodParticle, 3> food{};
  // Average activation of every cell with the particle on each side (kFoodSides order).
  std::array<std::vector<double>, 3> mean_activation;
  // Per step of the left and right runs.
  std::array<std::vector<TurnCorrelation>, 2> turn;
  std::vector<ProductCorrelation> products;  // the diffusive ones, of a GRN controller
  int inner_cells = 0;                       // cells off the outline
  std::optional<Instability> instability;    // the analysis stopped here

  // Fig 7: front minus side, per cell (side: kLeft or kRight).
  std::vector<double> change_to_front(FoodSide side) const;
};

// Runs the analysis from the simulation's current state (a matured body); after the free swim
// the body takes the experiment's perturbations, as the food tests do.
TurningAnalysis analyze_turning(BodySimulation& sim, const ModelParams& p, const TurningOptions& o);

// CSV: cell,x,y,front,left,right,front_minus_left,front_minus_right
std::string activation_change_csv(const TurningAnalysis& a);
// CSV: turn,step,expansion,contraction,activation,reached
std::string turn_correlation_csv(const TurningAnalysis& a);
// CSV: product_row,left_all,right_all,left_inner,right_inner,side,side_inner
std::string product_correlation_csv(const TurningAnalysis& a);

}  // namespace animat
