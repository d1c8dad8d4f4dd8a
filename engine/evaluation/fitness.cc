#include "engine/evaluation/fitness.h"

namespace animat {

double chemotaxis_fitness(const Evaluation& e, const FitnessParams& f, int food_tests) {
  double sum = e.displacement / f.c_m;
  for (int n = 0; n < food_tests; ++n)
    sum += 1.0 - e.remaining[n] / f.c_f + f.s_r * (1.0 - e.food_steps[n] / f.t_max);
  return sum;
}

}  // namespace animat
