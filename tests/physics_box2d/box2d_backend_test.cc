// What only the Box2D backend has: its point-mass skip, its scale to metres and its explicit
// drag, whose error against the native solver shrinks as Box2D takes more steps per step.
#include <gtest/gtest.h>

#include <cmath>

#include "physics_box2d/box2d_backend.h"
#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

BodySimulation box2d_sim(const ModelParams& p, const WaveformParams& w) {
  BodySimulation s(p, make_box2d_backend(p.physics, p.skips.box2d_point_masses),
                   std::make_unique<WaveformController>(w, p.development.max_cells));
  s.start_adult(slender_body());
  return s;
}

double largest_gap(const StateView& a, const StateView& b) {
  return std::max((a.x - b.x).abs().maxCoeff(), (a.y - b.y).abs().maxCoeff());
}

// skips.box2d_point_masses: cells as bodies without fixtures give the same trajectory, to the
// bit, as cells with circle fixtures that collide with nothing.
TEST(Box2dBackend, PointMassesChangeNoBit) {
  ModelParams on, off;
  off.skips.box2d_point_masses = false;
  BodySimulation a = box2d_sim(on, pulsation(0.15)), b = box2d_sim(off, pulsation(0.15));
  for (int t = 0; t < 300; ++t) {
    a.step();
    b.step();
  }
  EXPECT_EQ(largest_gap(a.state(), b.state()), 0.0);
}

// The drag is an explicit force in Box2D: more Box2D steps per step bring the body closer to
// the native solver's (implicit drag, double precision) after the same 300 steps.
TEST(Box2dBackend, MoreSubstepsConvergeTowardTheNativeSolver) {
  ModelParams p;
  const WaveformParams w = pulsation(0.15);
  BodySimulation native = waveform_sim(p, w, slender_body());
  for (int t = 0; t < 300; ++t) native.step();
  double previous = INFINITY;
  for (const int substeps : {4, 16, 64}) {
    p.physics.box2d.substeps = substeps;
    BodySimulation b = box2d_sim(p, w);
    for (int t = 0; t < 300; ++t) b.step();
    const double gap = largest_gap(b.state(), native.state());
    EXPECT_LT(gap, previous) << substeps << " sub-steps";
    previous = gap;
  }
  EXPECT_LT(previous, 0.5);  // u, on a 69 u body
}

// The scale to metres only moves Box2D inside its tolerances: halving or doubling it leaves
// the swimming body where it was to well under a cell radius.
TEST(Box2dBackend, ScaleToMetresBarelyMatters) {
  ModelParams p;
  const WaveformParams w = pulsation(0.15);
  BodySimulation ref = box2d_sim(p, w);
  for (int t = 0; t < 300; ++t) ref.step();
  for (const double scale : {0.05, 0.2}) {
    ModelParams q = p;
    q.physics.box2d.meters_per_unit = scale;
    BodySimulation b = box2d_sim(q, w);
    for (int t = 0; t < 300; ++t) b.step();
    EXPECT_LT(largest_gap(b.state(), ref.state()), 0.5) << scale << " m/u";
  }
}

}  // namespace
}  // namespace animat
