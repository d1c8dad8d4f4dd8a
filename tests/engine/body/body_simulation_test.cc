#include "engine/body/body_simulation.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.h"
#include "engine/body/controller_grn.h"
#include "genome/genome_random.h"
#include "genome/grn_viability.h"
#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

BodySimulation grn_sim(const ModelParams& p, const Network& net) {
  const int max_cells = p.development.max_cells;
  return BodySimulation(
      p, std::make_unique<NativeSolver>(p.physics),
      std::make_unique<GrnController<float>>(net, max_cells, p.diffusion, 3 * max_cells));
}

Genome genome_number(std::uint64_t i) {
  Rng rng(derive_seed(301, {i}));
  return random_genome(RandomGenomeParams{}, rng);
}

// 1,000 random genomes develop for 2,000 steps: no crash, no NaN, at most 32 cells, and every
// stopped run carries its reason.
TEST(BodySimulation, RandomGenomesDevelopSafely) {
  const ModelParams p;
  int unstable = 0, multicellular = 0, max_cells_seen = 0;
  for (int i = 0; i < 1000; ++i) {
    BodySimulation sim = grn_sim(p, decode(genome_number(i), p.grn));
    sim.start_zygote();
    const bool ok = sim.develop();
    const StateView s = sim.state();
    ASSERT_LE(sim.num_cells(), 32);
    max_cells_seen = std::max(max_cells_seen, sim.num_cells());
    multicellular += sim.num_cells() > 1;
    if (!ok) {
      ++unstable;
      ASSERT_TRUE(sim.instability().has_value());
      ASSERT_FALSE(sim.instability()->describe().empty());
      continue;
    }
    ASSERT_TRUE(s.x.allFinite() && s.y.allFinite() && s.vx.allFinite() && s.vy.allFinite()) << i;
  }
  RecordProperty("unstable", unstable);
  RecordProperty("multicellular", multicellular);
  RecordProperty("max_cells", max_cells_seen);
  EXPECT_GT(multicellular, 10);  // development happens at all
}

TEST(BodySimulation, DevelopmentGrowsAndMatures) {
  const ModelParams p;
  int found = 0;
  for (std::uint64_t i = 0; i < 3000 && found < 3; ++i) {
    const Network net = decode(genome_number(i), p.grn);
    if (!has_input_output_paths(net)) continue;
    BodySimulation sim = grn_sim(p, net);
    sim.start_zygote();
    if (!sim.develop() || sim.num_cells() < 4) continue;
    ++found;
    EXPECT_FALSE(sim.developing());
    EXPECT_EQ(sim.scene().num_springs(), static_cast<int>(sim.rest_lengths().size()));
    EXPECT_GT(sim.scene().outline.size(), 2u);
    // L0 is the length at maturation.
    const StateView s = sim.state();
    for (int e = 0; e < sim.scene().num_springs(); ++e) {
      const Edge& sp = sim.scene().springs[e];
      EXPECT_DOUBLE_EQ(sim.scene().rest0[e],
                       std::hypot(s.x[sp.b] - s.x[sp.a], s.y[sp.b] - s.y[sp.a]));
    }
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(sim.step());
    // The same simulation restarted from an adult body keeps nothing of the development.
    const int divided_at = sim.last_division_step();
    EXPECT_GE(divided_at, 0);
    sim.start_adult(sim.state().copy());
    EXPECT_EQ(sim.last_division_step(), -1) << "was " << divided_at;
    EXPECT_EQ(sim.steps_done(), 0);
  }
  EXPECT_EQ(found, 3);
}

TEST(BodySimulation, FoodSignalFallsWithDistance) {
  ModelParams p;
  const Network net = decode(genome_number(0), p.grn);
  BodySimulation sim = grn_sim(p, net);
  sim.start_adult(tapered_body());
  sim.food = FoodParticle{200.0, 0.0};
  sim.step();  // senses before moving
  const auto& c = dynamic_cast<const GrnController<float>&>(sim.controller());
  const auto in = c.grn().inputs();
  const int food = static_cast<int>(InputRole::kFood);
  const BodyState body = tapered_body();
  for (int i = 0; i < body.num_cells(); ++i)
    EXPECT_NEAR(in(food, i), std::max(0.0, 1.0 - std::hypot(body.x[i] - 200.0, body.y[i]) / 400.0),
                1e-6);
  EXPECT_EQ(in(static_cast<int>(InputRole::kBias), 0), 1.0f);
  EXPECT_EQ(in(0, 0), 0.0f);  // no morphogens after development
}

TEST(BodySimulation, AnAdultBodyLargerThanTheCellLimitIsRefused) {
  ModelParams p;
  p.development.max_cells = 8;
  BodySimulation sim = grn_sim(p, decode(genome_number(0), p.grn));
  const int rows[] = {3, 3, 3};
  EXPECT_THROW(sim.start_adult(rows_body(rows, 16.0)), InputError);
  const int fits[] = {3, 2, 3};
  EXPECT_NO_THROW(sim.start_adult(rows_body(fits, 16.0)));
}

}  // namespace
}  // namespace animat
