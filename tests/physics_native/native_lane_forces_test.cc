// The batched force evaluation: every lane gives the shared force laws' forces and drag blocks
// for that lane's state and actuation (to round-off: the batch is compiled without FMA
// contraction), and the same bits whatever the number of lanes and whatever the other lanes
// hold.
#include "physics_native/native_forces.h"

#include <gtest/gtest.h>

#include "engine/body/body_topology.h"
#include "physics_native/native_solver.h"
#include "tests/engine/body/sim_helpers.h"
#include "tests/physics_native/reference_forces.h"

namespace animat {
namespace {

using namespace animat::test;

struct Lane {
  BodyState state;
  std::vector<double> act;
};

Lane random_lane(const BodyState& body, Rng& rng) {
  Lane l{perturbed(body, rng, 2.0, 0.8), std::vector<double>(body.num_cells())};
  for (double& a : l.act) a = rng.uniform(-1.0, 1.0);
  return l;
}

WorldState pack(const std::vector<Lane>& lanes) {
  WorldState s;
  s.resize(lanes[0].state.num_cells(), static_cast<int>(lanes.size()));
  for (int l = 0; l < s.lanes; ++l)
    for (int i = 0; i < s.num_cells; ++i) {
      s.at(s.x, i, l) = lanes[l].state.x[i];
      s.at(s.y, i, l) = lanes[l].state.y[i];
      s.at(s.vx, i, l) = lanes[l].state.vx[i];
      s.at(s.vy, i, l) = lanes[l].state.vy[i];
    }
  return s;
}

std::vector<double> pack_act(const std::vector<Lane>& lanes) {
  const int n = static_cast<int>(lanes[0].act.size()), w = static_cast<int>(lanes.size());
  std::vector<double> act(std::size_t(n) * w);
  for (int l = 0; l < w; ++l)
    for (int i = 0; i < n; ++i) act[i * w + l] = lanes[l].act[i];
  return act;
}

TEST(NativeForces, EveryLaneIsTheSharedForceLawsAndTheSameBitsAtEveryWidth) {
  const BodyState body = tapered_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  ASSERT_GT(scene.num_chambers(), 0);
  const PhysicsParams p;
  Rng rng(41);
  std::vector<Lane> all;
  for (int l = 0; l < 8; ++l) all.push_back(random_lane(body, rng));
  WorldForces single[8];
  for (int l = 0; l < 8; ++l) {
    NativeForces one;
    one.prepare(scene, p, 1);
    one.set_actuation(pack_act({all[l]}));
    one.evaluate(pack({all[l]}), single[l]);
  }
  for (const int width : {1, 3, 4, 8}) {
    const std::vector<Lane> lanes(all.begin(), all.begin() + width);
    NativeForces batch;
    batch.prepare(scene, p, width);
    batch.set_actuation(pack_act(lanes));
    WorldForces out;
    for (int repeat = 0; repeat < 2; ++repeat) batch.evaluate(pack(lanes), out);
    for (int l = 0; l < width; ++l) {
      std::vector<double> rest(scene.rest0.size());
      actuated_rest_lengths(scene, lanes[l].act, p, rest);
      ForceSources f;
      DragJacobian j;
      j.resize(body.num_cells());
      reference_forces(scene, rest, p, lanes[l].state, f, &j);
      const double scale = f.spring.fx.abs().maxCoeff() + f.pressure.fx.abs().maxCoeff() + 1.0;
      for (int i = 0; i < body.num_cells(); ++i) {
        const int k = i * width + l;
        const std::string where = "width " + std::to_string(width) + " lane " + std::to_string(l) +
                                  " cell " + std::to_string(i);
        EXPECT_NEAR(out.fx[k], f.total.fx[i], 1e-13 * scale) << where;
        EXPECT_NEAR(out.fy[k], f.total.fy[i], 1e-13 * scale) << where;
        EXPECT_NEAR(out.gxx[k], j.xx[i], 1e-13 * (1.0 + j.xx.abs().maxCoeff())) << where;
        EXPECT_NEAR(out.gxy[k], j.xy[i], 1e-13 * (1.0 + j.xy.abs().maxCoeff())) << where;
        EXPECT_NEAR(out.gyy[k], j.yy[i], 1e-13 * (1.0 + j.yy.abs().maxCoeff())) << where;
        // The same bits as the lane alone.
        ASSERT_EQ(out.fx[k], single[l].fx[i]) << where;
        ASSERT_EQ(out.fy[k], single[l].fy[i]) << where;
        ASSERT_EQ(out.gxx[k], single[l].gxx[i]) << where;
        ASSERT_EQ(out.gxy[k], single[l].gxy[i]) << where;
        ASSERT_EQ(out.gyy[k], single[l].gyy[i]) << where;
      }
    }
  }
}

// A lane's forces do not depend on the other lanes: the same lane among other states, or alone.
TEST(NativeForces, ALaneIgnoresItsNeighbours) {
  const BodyState body = slender_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  Rng rng(7);
  const Lane mine = random_lane(body, rng);
  std::vector<Lane> crowd{random_lane(body, rng), mine, random_lane(body, rng),
                          random_lane(body, rng), random_lane(body, rng)};
  const PhysicsParams p;
  NativeForces alone, among;
  alone.prepare(scene, p, 1);
  among.prepare(scene, p, 5);
  alone.set_actuation(pack_act({mine}));
  among.set_actuation(pack_act(crowd));
  WorldForces a, b;
  alone.evaluate(pack({mine}), a);
  among.evaluate(pack(crowd), b);
  for (int i = 0; i < body.num_cells(); ++i) {
    EXPECT_EQ(a.fx[i], b.fx[i * 5 + 1]);
    EXPECT_EQ(a.fy[i], b.fy[i * 5 + 1]);
  }
}

}  // namespace
}  // namespace animat
