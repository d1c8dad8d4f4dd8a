#include "genome/grn_affinity.h"

#include <gtest/gtest.h>

#include "tests/genome/test_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

TEST(GrnAffinity, MaximalWhenPointsCoincide) {
  const GrnParams p;
  EXPECT_DOUBLE_EQ(affinity(T(3, 4), P(3, 4), p), p.affinity_max);
}

TEST(GrnAffinity, LinearInDistanceAndZeroAtAndBeyondCutoff) {
  GrnParams p;
  p.affinity_max = 2.0;
  p.affinity_distance = 2.0;
  EXPECT_DOUBLE_EQ(affinity(T(0, 0), P(1, 0), p), 1.0);
  EXPECT_DOUBLE_EQ(affinity(T(0, 0), P(0.6, 0.8), p), 1.0);  // distance 1 along a diagonal
  EXPECT_GT(affinity(T(0, 0), P(1.999, 0), p), 0.0);
  EXPECT_EQ(affinity(T(0, 0), P(2.0, 0), p), 0.0);
  EXPECT_EQ(affinity(T(0, 0), P(1.5, 1.5), p), 0.0);  // distance 2.12
  EXPECT_EQ(affinity(T(0, 0), P(9, 9), p), 0.0);
}

TEST(GrnAffinity, SignIsTheProductOfSigns) {
  const GrnParams p;
  const double w = affinity(T(0, 0), P(0.5, 0), p);
  ASSERT_GT(w, 0.0);
  EXPECT_EQ(affinity(T(0, 0, -1), P(0.5, 0, +1), p), -w);
  EXPECT_EQ(affinity(T(0, 0, +1), P(0.5, 0, -1), p), -w);
  EXPECT_EQ(affinity(T(0, 0, -1), P(0.5, 0, -1), p), w);
}

TEST(GrnAffinity, Symmetric) {
  const GrnParams p;
  EXPECT_EQ(affinity(T(1, 2), P(2, 1.5), p), affinity(T(2, 1.5), P(1, 2), p));
}

}  // namespace
}  // namespace animat
