// Each integrator's error against a fine-step RK4 reference falls at its order.
#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

constexpr int kSteps = 60;  // one pulsation period

BodyState run(ModelParams p, Integrator integ, int substeps) {
  p.physics.integrator = integ;
  p.physics.substeps = substeps;
  WaveformParams w = pulsation(0.5, 60.0, 0.25);
  w.shape = WaveShape::kSine;
  BodyState body = tapered_body();
  body.vx.setConstant(0.05);  // start moving: the drag is active from the first step
  BodySimulation sim = waveform_sim(p, w, body);
  for (int s = 0; s < kSteps; ++s) EXPECT_TRUE(sim.step());
  return sim.state();
}

double error(const BodyState& a, const BodyState& b) {
  return std::sqrt(((a.x - b.x).square() + (a.y - b.y).square()).mean());
}

// Least-squares slope of log(error) against log(h).
double fitted_order(const std::vector<int>& substeps, const std::vector<double>& errors) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(substeps.size());
  for (std::size_t i = 0; i < substeps.size(); ++i) {
    const double x = std::log(1.0 / substeps[i]), y = std::log(errors[i]);
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

void expect_order(const ModelParams& p, Integrator integ, std::vector<int> substeps, double order,
                  const char* label) {
  const BodyState ref = run(p, Integrator::kRk4, 1024);
  std::vector<double> errors;
  for (int s : substeps) errors.push_back(error(run(p, integ, s), ref));
  const double fitted = fitted_order(substeps, errors);
  std::string figures;
  for (std::size_t i = 0; i < substeps.size(); ++i)
    figures += std::to_string(substeps[i]) + ":" + std::to_string(errors[i]) + " ";
  ::testing::Test::RecordProperty(std::string(label) + "_order", std::to_string(fitted));
  ::testing::Test::RecordProperty(std::string(label) + "_errors", figures);
  EXPECT_NEAR(fitted, order, 0.3) << label << " errors by substeps: " << figures;
}

TEST(NativeConvergence, SemiImplicitEulerIsFirstOrder) {
  expect_order(ModelParams{}, Integrator::kSemiImplicitEuler, {16, 32, 64, 128, 256}, 1.0, "euler");
}
TEST(NativeConvergence, VelocityVerletIsSecondOrder) {
  expect_order(ModelParams{}, Integrator::kVelocityVerlet, {32, 64, 128, 256}, 2.0, "verlet");
}
TEST(NativeConvergence, Rk4IsFourthOrder) {
  expect_order(ModelParams{}, Integrator::kRk4, {4, 8, 16, 32}, 4.0, "rk4");
}

}  // namespace
}  // namespace animat
