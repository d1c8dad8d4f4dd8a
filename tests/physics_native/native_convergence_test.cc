// Each integrator's error against a fine-step RK4 reference falls at its order. The smooth scene
// (springs, damping, pressure, sine actuation) shows the orders cleanly; with the quadratic drag
// the force is only C1 in v (|v| v), which caps RK4 below 4 where velocities cross zero.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "tests/engine/body/sim_helpers.h"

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
  return sim.state().copy();
}

std::string g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

double error(const StateView& a, const BodyState& b) {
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

// Returns the fitted order and checks it lies in [low, high].
double expect_order(const ModelParams& p, Integrator integ, std::vector<int> substeps, double low,
                    double high, const char* label) {
  const BodyState ref = run(p, Integrator::kRk4, 2048);
  std::vector<double> errors;
  for (int s : substeps) errors.push_back(error(run(p, integ, s), ref));
  const double fitted = fitted_order(substeps, errors);
  std::string figures;
  for (std::size_t i = 0; i < substeps.size(); ++i)
    figures += std::to_string(substeps[i]) + ":" + g(errors[i]) + " ";
  ::testing::Test::RecordProperty(std::string(label) + "_order", g(fitted));
  ::testing::Test::RecordProperty(std::string(label) + "_errors", figures);
  EXPECT_GE(fitted, low) << label << " errors by substeps: " << figures;
  EXPECT_LE(fitted, high) << label << " errors by substeps: " << figures;
  return fitted;
}

ModelParams smooth() {
  return no_drag();
}

TEST(NativeConvergence, SemiImplicitEulerIsFirstOrder) {
  expect_order(smooth(), Integrator::kSemiImplicitEuler, {8, 16, 32, 64, 128}, 0.7, 1.3, "euler");
}
TEST(NativeConvergence, VelocityVerletIsSecondOrder) {
  expect_order(smooth(), Integrator::kVelocityVerlet, {8, 16, 32, 64, 128}, 1.7, 2.3, "verlet");
}
TEST(NativeConvergence, Rk4IsFourthOrder) {
  expect_order(smooth(), Integrator::kRk4, {4, 8, 16, 32, 64}, 3.7, 4.3, "rk4");
}

// The full model, quadratic drag included (the coupled implicit drag for Euler).
TEST(NativeConvergence, OrdersWithQuadraticDrag) {
  const ModelParams p;
  expect_order(p, Integrator::kSemiImplicitEuler, {16, 32, 64, 128, 256}, 0.7, 1.3, "drag_euler");
  expect_order(p, Integrator::kVelocityVerlet, {32, 64, 128, 256}, 1.7, 2.3, "drag_verlet");
  expect_order(p, Integrator::kRk4, {16, 32, 64, 128, 256}, 3.0, 4.3, "drag_rk4");
}

}  // namespace
}  // namespace animat
