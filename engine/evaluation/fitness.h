// The paper's fitness (Eq. 1) over test 1 and the food tests a task runs.
#pragma once

#include "engine/evaluation/evaluation_result.h"
#include "engine/model/model_params.h"

namespace animat {

// f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max)) over the first `food_tests`.
double chemotaxis_fitness(const Evaluation& e, const FitnessParams& f, int food_tests);

// The first term, d / c_m; with fitness.cap_locomotion and food tests, at most 1 + s_r.
double locomotion_term(double displacement, const FitnessParams& f, int food_tests);
// Test n's term, 1 - d_n / c_f + s_r (1 - t_n / t_max).
double food_term(const Evaluation& e, const FitnessParams& f, int n);

}  // namespace animat
