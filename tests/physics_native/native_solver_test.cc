// The native solver's world (physics_native/native_solver.h): each lane to the bit the same
// whatever the number of lanes, whatever the other lanes hold and after lanes are retired.
#include "physics_native/native_solver.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

struct Lane {
  BodyState start;
  std::vector<double> act;
};

std::vector<Lane> random_lanes(const BodyState& body, int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Lane> lanes;
  for (int l = 0; l < n; ++l) {
    Lane lane{perturbed(body, rng, 2.0, 0.8), std::vector<double>(body.num_cells())};
    for (double& a : lane.act) a = rng.uniform(-1.0, 1.0);
    lanes.push_back(lane);
  }
  return lanes;
}

// Every integrator and drag treatment of the native backend.
std::vector<PhysicsParams> settings() {
  std::vector<PhysicsParams> out;
  PhysicsParams p;
  out.push_back(p);  // semi-implicit Euler, coupled drag
  p.drag_solve.mode = DragImplicit::kCellBlocks;
  out.push_back(p);
  p = {};
  p.integrator = Integrator::kVelocityVerlet;
  p.substeps = 16;
  out.push_back(p);
  p.integrator = Integrator::kRk4;
  out.push_back(p);
  return out;
}

// Adult bodies whose outlines are rings (tapered, slender) and a line of cells (a tree).
std::vector<BodyState> bodies() {
  BodyState line;
  for (Eigen::ArrayXd* v : {&line.x, &line.y, &line.vx, &line.vy}) v->setZero(8);
  for (int i = 0; i < 8; ++i) line.x[i] = 16.0 * i;
  return {tapered_body(), slender_body(), line};
}

BodyScene scene_of(const BodyState& body) {
  BodyScene s;
  BodyFaces faces;
  build_adult_topology(body, s, faces);
  return s;
}

// Steps every lane `steps` times in one batch, at its own actuation.
std::vector<BodyState> run_batch(const BodyScene& scene, const PhysicsParams& p,
                                 const std::vector<Lane>& lanes, int steps) {
  NativeSolver batch(p);
  batch.set_scene(scene, lanes[0].start, static_cast<int>(lanes.size()));
  for (std::size_t l = 0; l < lanes.size(); ++l) batch.set_state(int(l), lanes[l].start);
  for (int s = 0; s < steps; ++s) {
    for (std::size_t l = 0; l < lanes.size(); ++l) batch.set_actuation(int(l), lanes[l].act);
    batch.step();
  }
  std::vector<BodyState> out;
  for (std::size_t l = 0; l < lanes.size(); ++l) out.push_back(batch.state(int(l)).copy());
  return out;
}

bool same_bits(const StateView& a, const StateView& b) {
  return (a.x == b.x).all() && (a.y == b.y).all() && (a.vx == b.vx).all() && (a.vy == b.vy).all();
}

TEST(NativeSolver, EveryLaneTheSameBitsAtEveryWidth) {
  for (const BodyState& body : bodies())
    for (const PhysicsParams& p : settings()) {
      const BodyScene scene = scene_of(body);
      const std::vector<Lane> all = random_lanes(body, 8, 11);
      std::vector<BodyState> alone;
      for (const Lane& l : all) alone.push_back(run_batch(scene, p, {l}, 40)[0]);
      for (int width : {2, 3, 4, 8}) {
        const std::vector<Lane> some(all.begin(), all.begin() + width);
        const std::vector<BodyState> together = run_batch(scene, p, some, 40);
        for (int l = 0; l < width; ++l)
          EXPECT_TRUE(same_bits(together[l], alone[l]))
              << "width " << width << " lane " << l << " cells " << scene.num_cells
              << " integrator " << int(p.integrator);
      }
    }
}

TEST(NativeSolver, RetiredLanesStopAndTheOthersGoOnTheSame) {
  const BodyScene scene = scene_of(tapered_body());
  const std::vector<Lane> lanes = random_lanes(tapered_body(), 4, 12);
  std::vector<BodyState> alone;
  for (const Lane& l : lanes) alone.push_back(run_batch(scene, {}, {l}, 60)[0]);
  NativeSolver batch(PhysicsParams{});
  batch.set_scene(scene, lanes[0].start, 4);
  for (int l = 0; l < 4; ++l) batch.set_state(l, lanes[l].start);
  BodyState frozen;
  for (int s = 0; s < 60; ++s) {
    if (s == 10) {
      batch.retire(2);
      frozen = batch.state(2).copy();
    }
    if (s == 20) {
      batch.retire(0);  // two of four left: packed into two slots
      EXPECT_EQ(batch.width(), 2);
    }
    for (int l = 0; l < 4; ++l) batch.set_actuation(l, lanes[l].act);
    batch.step();
  }
  EXPECT_TRUE(same_bits(batch.state(1), alone[1]));
  EXPECT_TRUE(same_bits(batch.state(3), alone[3]));
  EXPECT_TRUE(same_bits(batch.state(2), frozen));
}

// One body is a world of one lane: a body steps to the same bits alone or as a lane of a world
// of three, in the adult and in development (developmental drag, its own sub-steps).
TEST(NativeSolver, OneBodyIsALaneToTheBit) {
  for (const bool development : {false, true})
    for (const BodyState& body : bodies())
      for (PhysicsParams p : settings()) {
        BodyScene scene = scene_of(body);
        scene.development = development;
        p.development_substeps = p.substeps;  // explicit integrators need them for dev drag
        const std::vector<Lane> lanes = random_lanes(body, 3, 13);
        NativeSolver single(p);
        single.set_scene(scene, lanes[1].start);
        for (int s = 0; s < 5; ++s) {
          single.set_actuation(0, lanes[1].act);
          single.step();
        }
        NativeSolver world(p);
        world.set_scene(scene, body, 3);
        for (int l = 0; l < 3; ++l) world.set_state(l, lanes[l].start);
        for (int s = 0; s < 5; ++s) {
          for (int l = 0; l < 3; ++l) world.set_actuation(l, lanes[l].act);
          world.step();
        }
        ASSERT_TRUE(single.state(0).x.allFinite());
        EXPECT_TRUE(same_bits(world.state(1), single.state(0)))
            << int(p.integrator) << " development " << development;
      }
}

}  // namespace
}  // namespace animat
