// Two evaluations with the same outcome: viability, reason, cells, the tests' measures and the
// fitness, each compared exactly.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "engine/evaluation/evaluation_result.h"

namespace animat::test {

inline void expect_same(const Evaluation& a, const Evaluation& b, const std::string& what) {
  EXPECT_EQ(a.viable, b.viable) << what;
  EXPECT_EQ(a.reason, b.reason) << what;
  EXPECT_EQ(a.fitness, b.fitness) << what;
  EXPECT_EQ(a.displacement, b.displacement) << what;
  EXPECT_EQ(a.remaining, b.remaining) << what;
  EXPECT_EQ(a.food_steps, b.food_steps) << what;
  EXPECT_EQ(a.cells, b.cells) << what;
}

}  // namespace animat::test
