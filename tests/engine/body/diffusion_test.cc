#include "engine/body/diffusion.h"

#include <cstring>

#include <gtest/gtest.h>

#include <cmath>

#include "base/rng.h"
#include "engine/body/body_topology.h"
#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

template <typename T>
double worst_relative_drift(int steps) {
  using M = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  BodyScene sc;
  build_adult_topology(tapered_body(), sc);
  const int n = sc.num_cells;
  Rng rng(201);
  M c(3, n);
  for (int r = 0; r < 3; ++r)
    for (int j = 0; j < n; ++j) c(r, j) = static_cast<T>(rng.uniform(0, 10));
  const std::vector<int> rows = {0, 2};  // row 1 is not diffusive
  std::vector<T> flux(sc.springs.size());
  const Eigen::Matrix<T, Eigen::Dynamic, 1> total0 = c.rowwise().sum();
  const Eigen::Matrix<T, 1, Eigen::Dynamic> fixed_row = c.row(1);
  double worst = 0;
  for (int s = 0; s < steps; ++s) {
    diffuse(c, rows, sc.springs, 0.05, std::span<T>(flux));
    for (int r : rows)
      worst =
          std::max(worst, std::abs(double(c.row(r).sum()) - double(total0[r])) / double(total0[r]));
  }
  EXPECT_EQ(c.row(1), fixed_row);
  // It did diffuse: the spread shrank.
  EXPECT_LT(double(c.row(0).maxCoeff() - c.row(0).minCoeff()), 1.0);
  return worst;
}

TEST(Diffusion, ConservesEachProductInDouble) {
  const double drift = worst_relative_drift<double>(1000);
  RecordProperty("double_relative_drift", std::to_string(drift));
  EXPECT_LE(drift, 1e-12);
}

// Float state (the GRN's default precision) conserves to float round-off only.
TEST(Diffusion, ConservesEachProductInFloatToRoundOff) {
  const double drift = worst_relative_drift<float>(1000);
  RecordProperty("float_relative_drift", std::to_string(drift));
  EXPECT_LE(drift, 1e-5);
}

TEST(Diffusion, FluxFlowsDownTheGradient) {
  Eigen::MatrixXd c(1, 2);
  c << 1.0, 3.0;
  const std::vector<Edge> springs = {{0, 1}};
  std::vector<double> flux(1);
  const std::vector<int> rows = {0};
  diffuse(c, rows, springs, 0.05, std::span<double>(flux));
  EXPECT_DOUBLE_EQ(c(0, 0), 1.1);
  EXPECT_DOUBLE_EQ(c(0, 1), 2.9);
}

}  // namespace
}  // namespace animat
