#include "engine/model/instability_guard.h"

#include <gtest/gtest.h>

#include <limits>

#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

TEST(InstabilityGuard, NamesStepQuantityAndCell) {
  GuardParams g;
  BodyState s = tapered_body();
  EXPECT_FALSE(check_stability(s, g, 0));
  s.vx[3] = std::numeric_limits<double>::quiet_NaN();
  auto bad = check_stability(s, g, 17);
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->step, 17);
  EXPECT_STREQ(bad->quantity, "velocity");
  EXPECT_EQ(bad->cell, 3);
  s = tapered_body();
  s.y[5] = std::numeric_limits<double>::infinity();
  EXPECT_STREQ(check_stability(s, g, 0)->quantity, "position");
  s = tapered_body();
  s.vy[7] = 60.0;
  bad = check_stability(s, g, 0);
  ASSERT_TRUE(bad);
  EXPECT_STREQ(bad->quantity, "speed");
  EXPECT_EQ(bad->cell, 7);
  EXPECT_NEAR(bad->value, 60.0, 1e-12);
  s = tapered_body();
  s.x[19] = 5000.0;
  EXPECT_STREQ(check_stability(s, g, 0)->quantity, "extent");
  EXPECT_NE(bad->describe().find("cell 7"), std::string::npos);
}

// An explicit integrator with far too large a step blows up: the guard stops the run with a
// reason, and no NaN escapes into the state it reports.
TEST(InstabilityGuard, StopsABlownUpSimulation) {
  ModelParams p;
  p.physics.integrator = Integrator::kVelocityVerlet;
  p.physics.substeps = 1;
  p.physics.spring_k = 8.0;
  BodySimulation sim = waveform_sim(p, pulsation(0.5), tapered_body());
  int steps = 0;
  while (sim.step() && steps < 10000) ++steps;
  ASSERT_TRUE(sim.instability().has_value());
  EXPECT_LT(steps, 10000);
  EXPECT_FALSE(sim.step());  // stays stopped
  EXPECT_EQ(sim.instability()->step, steps);
}

}  // namespace
}  // namespace animat
