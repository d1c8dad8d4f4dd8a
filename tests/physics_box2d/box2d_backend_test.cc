// The Box2D backend's first checks; the conformance suite shared with the native solver and
// the cross-validation against it come with the cross-validation work.
#include "physics_box2d/box2d_backend.h"

#include <gtest/gtest.h>

#include <cmath>

#include "genome/rng.h"
#include "tests/engine/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

BodySimulation box2d_sim(const ModelParams& p, const WaveformParams& w, const BodyState& body) {
  BodySimulation sim(p, make_box2d_backend(p.physics),
                     std::make_unique<WaveformController>(w, p.development.max_cells));
  sim.start_adult(body);
  return sim;
}

// Box2D integrates the quadratic drag explicitly (a force before each Step), so it needs the
// sub-steps an explicit integrator needs: 4 blow up, 16 are stable (measured).
ModelParams box2d_params() {
  ModelParams p;
  p.physics.substeps = 16;
  return p;
}

TEST(Box2dBackend, PulsationSwimsTowardThePointedOrTheBluntEnd) {
  const BodyState body = slender_body();
  for (double rise : {0.15, 0.85}) {
    BodySimulation sim = box2d_sim(box2d_params(), pulsation(rise, 20.0), body);
    for (int s = 0; s < 5000; ++s) ASSERT_TRUE(sim.step());
    const double moved = centre_x(sim.state()) - centre_x(body);
    if (rise < 0.5) {
      EXPECT_GE(moved, length_x(body));
    } else {
      EXPECT_LE(moved, -length_x(body));
    }
  }
}

// Box2D works in float: each cell's force is rounded to float (relative 6e-8), so the internal
// forces no longer cancel exactly, and the drift adds up over 2,000 x 16 Box2D steps (measured
// 3.4e-4 relative). The native solver holds the same check to 1e-9 in double.
TEST(Box2dBackend, MomentumConservedWithoutDragToFloatPrecision) {
  ModelParams p = no_drag(box2d_params());
  BodyState body = tapered_body();
  Rng rng(401);
  for (int i = 0; i < body.num_cells(); ++i) {
    body.vx[i] = 0.05 + rng.uniform(-0.02, 0.02);
    body.vy[i] = -0.03 + rng.uniform(-0.02, 0.02);
  }
  BodySimulation sim = box2d_sim(p, pulsation(0.15), body);
  const double px0 = sim.state().vx.sum(), py0 = sim.state().vy.sum();
  for (int s = 0; s < 2000; ++s) ASSERT_TRUE(sim.step());
  const double err =
      std::hypot(sim.state().vx.sum() - px0, sim.state().vy.sum() - py0) / std::hypot(px0, py0);
  EXPECT_LE(err, 1e-3);
}

TEST(Box2dBackend, SnapshotRestoreReplaysExactly) {
  BodySimulation sim = box2d_sim(box2d_params(), pulsation(0.15), tapered_body());
  for (int s = 0; s < 50; ++s) sim.step();
  const SimulationSnapshot snap = sim.snapshot();
  for (int s = 0; s < 100; ++s) sim.step();
  const BodyState first = sim.state();
  sim.restore(snap);
  for (int s = 0; s < 100; ++s) sim.step();
  EXPECT_TRUE((sim.state().x == first.x).all() && (sim.state().y == first.y).all());
}

}  // namespace
}  // namespace animat
