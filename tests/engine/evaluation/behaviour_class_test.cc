// The behaviour classes' rule on traces built to be each class.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "engine/evaluation/behaviour_class.h"

namespace animat {
namespace {

// 9 cells on a 3 x 3 grid: along = column / 2 (rear 0 .. front 1), across = |row - 1|.
ActivationTrace grid_trace(const std::function<double(int cell, int step)>& act) {
  ActivationTrace t;
  t.cells = 9;
  for (int i = 0; i < 9; ++i) {
    t.along.push_back((i % 3) / 2.0);
    t.across.push_back(std::abs(i / 3 - 1));
  }
  for (int s = 0; s < 600; ++s)
    for (int i = 0; i < 9; ++i) t.activation.push_back(act(i, s));
  return t;
}

// A sawtooth of period 60 rising during `rise` of it.
double saw(int step, double rise) {
  const double u = (step % 60) / 60.0;
  return u < rise ? -1 + 2 * u / rise : 1 - 2 * (u - rise) / (1 - rise);
}

TEST(BehaviourClass, SynchronousFastRiseIsPulsationWithFastExpansion) {
  const BehaviourClass b =
      classify_behaviour(grid_trace([](int, int s) { return saw(s, 1 / 6.0); }));
  EXPECT_EQ(b.name, "pulsation");
  EXPECT_EQ(b.detail, "fast expansion, slow contraction");
  EXPECT_GT(b.synchrony, 0.99);
}

TEST(BehaviourClass, SynchronousSlowRiseIsPulsationWithFastContraction) {
  const BehaviourClass b =
      classify_behaviour(grid_trace([](int, int s) { return saw(s, 5 / 6.0); }));
  EXPECT_EQ(b.name, "pulsation");
  EXPECT_EQ(b.detail, "slow expansion, fast contraction");
}

TEST(BehaviourClass, UnevenSwingsAreTailFinsOrUndulation) {
  const double pi = std::numbers::pi;
  // Only the rear column swings, out of phase with a weak rest.
  EXPECT_EQ(classify_behaviour(grid_trace([&](int i, int s) {
              return i % 3 == 0 ? std::sin(2 * pi * s / 60) : 0.1 * std::cos(2 * pi * s / 60);
            })).name,
            "tail");
  // Only the outer rows swing, in antiphase (left and right fins).
  EXPECT_EQ(classify_behaviour(grid_trace([&](int i, int s) {
              const int row = i / 3;
              return row == 1 ? 0.05 * std::sin(2 * pi * s / 60)
                              : (row == 0 ? 1 : -1) * std::sin(2 * pi * s / 60);
            })).name,
            "fins");
  // Every cell swings alike, a travelling wave from rear to front.
  EXPECT_EQ(classify_behaviour(grid_trace([&](int i, int s) {
              return std::sin(2 * pi * (s / 60.0 - (i % 3) / 3.0));
            })).name,
            "undulation");
}

TEST(BehaviourClass, NoActuationIsStill) {
  EXPECT_EQ(classify_behaviour(grid_trace([](int, int) { return 0.3; })).name, "still");
}

}  // namespace
}  // namespace animat
