#include "engine/evaluation/fitness.h"

#include <algorithm>

namespace animat {

double locomotion_term(double displacement, const FitnessParams& f, int food_tests) {
  const double term = displacement / f.c_m;
  return f.cap_locomotion && food_tests > 0 ? std::min(term, 1.0 + f.s_r) : term;
}

double food_term(const Evaluation& e, const FitnessParams& f, int n) {
  return 1.0 - e.remaining[n] / f.c_f + f.s_r * (1.0 - e.food_steps[n] / f.t_max);
}

double chemotaxis_fitness(const Evaluation& e, const FitnessParams& f, int food_tests) {
  double sum = locomotion_term(e.displacement, f, food_tests);
  for (int n = 0; n < food_tests; ++n) sum += food_term(e, f, n);
  return sum;
}

}  // namespace animat
