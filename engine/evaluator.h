// One individual's evaluation (MODEL.md sections 6-7): viability checks at the cheapest point
// (decoded GRN -> end of development -> test 1), then the food tests from one snapshot, and
// the fitness of Eq. 1. Locomotion-only experiments stop after test 1.
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "engine/evaluation_food.h"
#include "engine/experiment.h"
#include "engine/experiment_scene.h"
#include "genome/genome.h"

namespace animat {

struct Evaluation {
  bool viable = false;
  std::string reason;  // why not viable, e.g. "(ii) division at step 1950"; empty if viable
  double fitness = 0.0;
  double displacement = 0.0;                      // u, test 1
  std::array<double, kNumFoodTests> remaining{};  // u, d_n
  std::array<int, kNumFoodTests> food_steps{};    // t_n
  int cells = 0;
  long long simulated_steps = 0;  // for evaluations-per-second figures
};

// f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max)); only the first term for the
// locomotion task.
double fitness_of(const Evaluation& e, const FitnessParams& f, Task task);

// `seed` places the food particles (derived per run, generation and individual by the GA).
Evaluation evaluate(const Genome& genome, const Experiment& e, const BackendFactory& make,
                    std::uint64_t seed);

}  // namespace animat
