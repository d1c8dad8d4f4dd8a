// What one evaluation measured (docs/model.md section 10), and whether the individual is viable.
#pragma once

#include <array>
#include <string>

namespace animat {

inline constexpr int kNumFoodTests = 4;

struct Evaluation {
  bool viable = false;
  std::string reason;  // why not viable, e.g. "(ii) division at step 1950"; empty if viable
  double fitness = 0.0;
  double displacement = 0.0;                      // u, test 1
  std::array<double, kNumFoodTests> remaining{};  // u, d_n
  std::array<int, kNumFoodTests> food_steps{};    // t_n
  int cells = 0;
  int chambers = 0;   // of the adult as grown
  bool line = false;  // it grew a line: no chamber, every cell on one axis (body_shape.h)
  long long simulated_steps = 0;  // for evaluations-per-second figures
};

}  // namespace animat
