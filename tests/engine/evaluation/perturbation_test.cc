// The perturbation section: off it is no key of the experiment and changes no bit; on, each
// perturbation does what it says to the adult (a recording controller sees its inputs and
// springs) and changes a chemotactic champion's food tests, the same for the same seed at every
// batch width and on both backends.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "base/atomic_file.h"
#include "base/input_error.h"
#include "engine/config/experiment.h"
#include "engine/evaluation/evaluation_food.h"
#include "engine/evaluation/evaluator.h"
#include "engine/model/ordered_sum.h"
#include "genome/genome_file.h"
#include "plugins/first_party.h"
#include "tests/engine/body/sim_helpers.h"
#include "tests/engine/evaluation/expect_evaluation.h"

namespace animat {
namespace {

using test::expect_same;

constexpr int kFood = static_cast<int>(InputRole::kFood);

// Expands every cell by 0.3 (1 + sin(0.3 step)) / 2 and remembers what the last step was given.
class Recorder final : public CellController {
 public:
  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<Recorder>(*this);
  }
  void set_num_cells(int n) override { cells = n; }
  void copy_cell(int, int) override {}
  void set_output(OutputRole, int, double) override {}
  void step(int step, const Eigen::MatrixXd& inputs, std::span<const Edge> springs) override {
    food.assign(cells, 0.0);
    for (int i = 0; i < cells; ++i) food[i] = inputs(kFood, i);
    exchanged_along = static_cast<int>(springs.size());
    expansion = 0.15 * (1.0 + std::sin(0.3 * step));
  }
  double output(OutputRole role, int) const override {
    return role == OutputRole::kExpansion ? expansion : 0.0;
  }

  int cells = 0;
  std::vector<double> food;
  int exchanged_along = -1;
  double expansion = 0.0;
};

struct Adult {
  BodySimulation sim;
  const Recorder& recorder() const { return dynamic_cast<const Recorder&>(sim.controller()); }
};

// The tapered body (20 cells, 6 of them inside its outline) with food ahead of it.
Adult adult(const PerturbationParams& pp, std::uint64_t evaluation_seed = 0) {
  ModelParams p;
  Adult a{
      BodySimulation(p, std::make_unique<NativeSolver>(p.physics), std::make_unique<Recorder>())};
  a.sim.start_adult(test::tapered_body());
  a.sim.perturb(pp, evaluation_seed);
  a.sim.food = FoodParticle{300.0, 40.0};
  return a;
}

std::vector<double> rest_after(Adult& a, int steps) {
  for (int s = 0; s < steps; ++s) EXPECT_TRUE(a.sim.step());
  const std::span<const double> r = a.sim.rest_lengths();
  return {r.begin(), r.end()};
}

TEST(Perturbation, AllOffLeavesTheSimulationToTheBit) {
  PerturbationParams off;
  off.seed = 7;
  ModelParams p;
  BodySimulation plain(p, std::make_unique<NativeSolver>(p.physics), std::make_unique<Recorder>());
  plain.start_adult(test::tapered_body());
  plain.food = FoodParticle{300.0, 40.0};
  Adult a = adult(off);
  for (int s = 0; s < 50; ++s) {
    ASSERT_TRUE(plain.step());
    ASSERT_TRUE(a.sim.step());
  }
  const StateView s = plain.state(), t = a.sim.state();
  for (int i = 0; i < plain.num_cells(); ++i) {
    EXPECT_EQ(s.x[i], t.x[i]);
    EXPECT_EQ(s.y[i], t.y[i]);
    EXPECT_EQ(s.vx[i], t.vx[i]);
    EXPECT_EQ(s.vy[i], t.vy[i]);
  }
  EXPECT_EQ(a.sim.rest_lengths().size(), plain.rest_lengths().size());
}

TEST(Perturbation, SurfaceSensingLeavesTheCellsInsideTheOutlineAt0) {
  PerturbationParams pp;
  pp.sensing = Sensing::kSurface;
  Adult all = adult({}), surface = adult(pp);
  rest_after(all, 1);
  rest_after(surface, 1);
  std::vector<char> on_outline(surface.sim.num_cells(), 0);
  for (int e : surface.sim.scene().outline)
    on_outline[surface.sim.scene().springs[e].a] = on_outline[surface.sim.scene().springs[e].b] = 1;
  int inside = 0;
  for (int i = 0; i < surface.sim.num_cells(); ++i) {
    ASSERT_GT(all.recorder().food[i], 0.0) << i;
    EXPECT_EQ(surface.recorder().food[i], on_outline[i] ? all.recorder().food[i] : 0.0) << i;
    inside += !on_outline[i];
  }
  EXPECT_GT(inside, 0);
}

TEST(Perturbation, WithoutExchangeTheControllerIsGivenNoSpring) {
  PerturbationParams pp;
  pp.exchange = false;
  Adult with = adult({}), without = adult(pp);
  rest_after(with, 1);
  rest_after(without, 1);
  EXPECT_EQ(with.recorder().exchanged_along, with.sim.scene().num_springs());
  EXPECT_EQ(without.recorder().exchanged_along, 0);
}

TEST(Perturbation, DeadCellsNeitherSenseNorActuate) {
  PerturbationParams pp;
  pp.dead_cells = 4;
  pp.seed = 3;
  Adult a = adult(pp);
  const std::vector<double> rest = rest_after(a, 3);
  std::vector<char> dead(a.sim.num_cells());
  int n = 0;
  for (int i = 0; i < a.sim.num_cells(); ++i) n += dead[i] = a.recorder().food[i] == 0.0;
  EXPECT_EQ(n, 4);
  // L = (1 + A_max (act_a + act_b)) L0, a dead end's act 0.
  const BodyScene& scene = a.sim.scene();
  const double amax = ModelParams().physics.actuation_max;
  const double e = 0.15 * (1.0 + std::sin(0.3 * 2));  // the last step's expansion
  for (int s = 0; s < scene.num_springs(); ++s) {
    const int alive = !dead[scene.springs[s].a] + !dead[scene.springs[s].b];
    EXPECT_DOUBLE_EQ(rest[s], (1.0 + amax * alive * e) * scene.rest0[s]) << s;
  }
  // The same seed draws the same cells; another seed others.
  Adult again = adult(pp);
  rest_after(again, 3);
  EXPECT_EQ(again.recorder().food, a.recorder().food);
  pp.seed = 4;
  Adult other = adult(pp);
  rest_after(other, 3);
  EXPECT_NE(other.recorder().food, a.recorder().food);
}

TEST(Perturbation, BrokenSpringsAreRemovedAndTheirChambersWithThem) {
  const int springs = adult({}).sim.scene().num_springs();
  const int chambers = adult({}).sim.scene().num_chambers();
  PerturbationParams pp;
  pp.broken_springs = 5;
  pp.seed = 11;
  Adult a = adult(pp);
  const BodyScene& s = a.sim.scene();
  EXPECT_EQ(s.num_springs(), springs - 5);
  EXPECT_EQ(static_cast<int>(s.rest0.size()), springs - 5);
  EXPECT_LT(s.num_chambers(), chambers);
  for (int e : s.outline) EXPECT_LT(e, s.num_springs());
  for (int e : s.chamber_edges) EXPECT_LT(e, s.num_springs());
  rest_after(a, 20);
  EXPECT_TRUE(a.sim.state().x.allFinite());
  pp.broken_springs = 1000;  // at most all
  EXPECT_EQ(adult(pp).sim.scene().num_springs(), 0);
}

TEST(Perturbation, FrozenSpringsKeepTheirRestLength) {
  PerturbationParams pp;
  pp.frozen_springs = 6;
  pp.seed = 5;
  Adult a = adult(pp), plain = adult({});
  const std::span<const double> r = a.sim.rest_lengths();
  const std::vector<double> before(r.begin(), r.end());
  const std::vector<double> after = rest_after(a, 4), moving = rest_after(plain, 4);
  int kept = 0;
  for (std::size_t s = 0; s < after.size(); ++s) {
    kept += after[s] == before[s];
    if (after[s] != before[s]) {
      EXPECT_EQ(after[s], moving[s]) << s;
    }
  }
  EXPECT_EQ(kept, 6);
}

TEST(Perturbation, NoiseIsSeededAndKeepsTheSignalAtOrAbove0) {
  PerturbationParams pp;
  pp.sensor_noise = 2.0;
  pp.actuation_noise = 0.2;
  pp.seed = 9;
  Adult clean = adult({}), noisy = adult(pp), again = adult(pp);
  const std::vector<double> clean_rest = rest_after(clean, 2), noisy_rest = rest_after(noisy, 2);
  EXPECT_EQ(rest_after(again, 2), noisy_rest);
  EXPECT_EQ(again.recorder().food, noisy.recorder().food);
  EXPECT_NE(noisy.recorder().food, clean.recorder().food);
  EXPECT_NE(noisy_rest, clean_rest);
  for (double c : noisy.recorder().food) EXPECT_GE(c, 0.0);
}

// With redraw the damage comes from the evaluation's seed too; without, that seed is ignored.
TEST(Perturbation, RedrawDrawsTheDamageAnewForEachEvaluation) {
  const auto dead = [](const PerturbationParams& pp, std::uint64_t evaluation_seed) {
    Adult a = adult(pp, evaluation_seed);
    rest_after(a, 1);
    return a.recorder().food;  // 0 where a cell is dead
  };
  PerturbationParams pp;
  pp.dead_cells = 5;
  pp.seed = 3;
  EXPECT_EQ(dead(pp, 1), dead(pp, 2));
  EXPECT_EQ(dead(pp, 1), dead(pp, 0));
  pp.redraw = true;
  EXPECT_EQ(dead(pp, 1), dead(pp, 1));
  EXPECT_NE(dead(pp, 1), dead(pp, 2));
  EXPECT_NE(dead(pp, 2), dead(pp, 3));
  for (double c : dead(pp, 7)) EXPECT_GE(c, 0.0);
  int n = 0;
  for (double c : dead(pp, 7)) n += c == 0.0;
  EXPECT_EQ(n, 5);
}

// Named damage is of the cells and springs named, besides the drawn ones; a frozen spring is
// named by its index as grown, whatever broke before it.
TEST(Perturbation, NamedCellsAndSpringsAreDamagedBesidesTheDrawnOnes) {
  const auto dead_of = [](Adult& a) {
    rest_after(a, 2);
    std::vector<int> dead;
    for (int i = 0; i < a.sim.num_cells(); ++i)
      if (a.recorder().food[i] == 0.0) dead.push_back(i);
    return dead;
  };
  PerturbationParams pp;
  pp.dead_cell_list = {0, 5, 5, 99};  // repeated and missing indices are ignored
  Adult named = adult(pp);
  EXPECT_EQ(dead_of(named), (std::vector<int>{0, 5}));
  pp.dead_cells = 2;
  pp.seed = 3;
  Adult both = adult(pp);
  const std::vector<int> dead = dead_of(both);
  EXPECT_EQ(dead.size(), 4u);
  EXPECT_TRUE(std::ranges::binary_search(dead, 0) && std::ranges::binary_search(dead, 5));

  const BodyScene grown = adult({}).sim.scene();
  PerturbationParams broken;
  broken.broken_spring_list = {3};
  broken.frozen_spring_list = {3, 7};  // 3 is gone; 7 is now 6
  Adult b = adult(broken);
  ASSERT_EQ(b.sim.scene().num_springs(), grown.num_springs() - 1);
  for (int e = 0; e < b.sim.scene().num_springs(); ++e) {
    const Edge& was = grown.springs[e < 3 ? e : e + 1];
    EXPECT_EQ(b.sim.scene().springs[e].a, was.a);
    EXPECT_EQ(b.sim.scene().springs[e].b, was.b);
  }
  const std::span<const double> r = b.sim.rest_lengths();
  const std::vector<double> before(r.begin(), r.end());
  const std::vector<double> after = rest_after(b, 4);
  for (std::size_t e = 0; e < after.size(); ++e) EXPECT_EQ(after[e] == before[e], e == 6) << e;
}

// A distractor's signal adds to the food's, from the mirror image it was given.
TEST(Perturbation, ADistractorAddsItsSignal) {
  PerturbationParams pp;
  pp.distractor = 0.5;
  Adult plain = adult({}), lured = adult(pp);
  lured.sim.food->decoy_x = 100.0;
  lured.sim.food->decoy_y = -40.0;
  const BodyState s = lured.sim.state().copy();
  rest_after(plain, 1);
  rest_after(lured, 1);
  const double range = ModelParams().food.range;
  for (int i = 0; i < lured.sim.num_cells(); ++i) {
    const double decoy = std::max(0.0, 1.0 - std::hypot(s.x[i] - 100.0, s.y[i] + 40.0) / range);
    ASSERT_GT(decoy, 0.0);
    EXPECT_NEAR(lured.recorder().food[i], plain.recorder().food[i] + 0.5 * decoy, 1e-12) << i;
  }
}

// Moving food: placed with its velocity (the direction from the main axis, mirrored on the
// right) and a mirror-image decoy, it moves by its velocity each step of the simulation.
TEST(Perturbation, MovingFoodIsPlacedWithItsVelocityAndMovesEachStep) {
  ModelParams p;
  p.perturbation.food_speed = 0.02;
  p.perturbation.food_direction_deg = 90.0;  // away from the axis
  const BodyState body = test::tapered_body();
  const StateView s = body;
  for (const double side : {1.0, -1.0}) {
    Rng rng(4);
    const FoodPlacement placed = place_food(s, 1.0, 0.0, side, p, rng);
    EXPECT_NEAR(placed.food.vx, 0.0, 1e-15);
    EXPECT_NEAR(placed.food.vy, side * 0.02, 1e-15);
    EXPECT_NEAR(placed.food.decoy_x, placed.food.x, 1e-9);
    EXPECT_NEAR(placed.food.decoy_y - ordered_mean(s.y), ordered_mean(s.y) - placed.food.y, 1e-9);
    // Off, the same draw places the same particle, still.
    ModelParams off;
    Rng again(4);
    const FoodPlacement still = place_food(s, 1.0, 0.0, side, off, again);
    EXPECT_EQ(still.food.x, placed.food.x);
    EXPECT_EQ(still.food.y, placed.food.y);
    EXPECT_EQ(still.food.vx, 0.0);
    EXPECT_EQ(still.food.vy, 0.0);
  }
  PerturbationParams pp;
  pp.food_speed = 0.02;
  Adult a = adult(pp);
  a.sim.food->vx = 0.01;
  a.sim.food->vy = -0.02;
  rest_after(a, 10);
  EXPECT_NEAR(a.sim.food->x, 300.1, 1e-12);
  EXPECT_NEAR(a.sim.food->y, 39.8, 1e-12);
}

// Each push changes every cell's velocity by the impulse in one direction: before the first
// push the run is the unpushed one to the bit; one step after it the centre of mass moves
// apart by about half the push (the fluid takes the rest within that step), in proportion to
// the push; another seed pushes another way.
TEST(Perturbation, APushMovesTheBodyEveryNSteps) {
  const auto mean_v = [](const Adult& a) {
    const StateView s = a.sim.state();
    return std::array<double, 2>{s.vx.mean(), s.vy.mean()};
  };
  // The centre of mass's velocity after `steps` steps, minus the unpushed body's.
  const auto kick = [&](double impulse, int seed, int steps) {
    PerturbationParams pp;
    pp.impulse = impulse;
    pp.impulse_every = 10;
    pp.seed = seed;
    Adult plain = adult({}), pushed = adult(pp);
    rest_after(plain, steps);
    rest_after(pushed, steps);
    const auto [px, py] = mean_v(plain);
    const auto [qx, qy] = mean_v(pushed);
    return std::array<double, 2>{qx - px, qy - py};
  };
  EXPECT_EQ(kick(0.05, 0, 10), (std::array<double, 2>{0.0, 0.0}));
  const auto [x, y] = kick(0.05, 0, 11);
  const double size = std::hypot(x, y);
  EXPECT_GT(size, 0.3 * 0.05);
  EXPECT_LT(size, 0.05);
  const auto [sx, sy] = kick(0.005, 0, 11);
  EXPECT_NEAR(std::hypot(sx, sy) / size, 0.1, 0.01);
  const auto [ox, oy] = kick(0.05, 1, 11);
  EXPECT_GT(std::hypot(ox - x, oy - y), 0.1 * size) << "seeds 0 and 1 push alike";
}

// The experiment a shipped genome was evolved under, at its evaluation seed.
struct Champion {
  Genome genome;
  Experiment experiment;
  std::uint64_t seed = 0;
  double fitness = 0.0;  // as recorded
};

Champion champion(const std::string& name) {
  const std::filesystem::path file =
      std::filesystem::path(ANIMAT_SOURCE_DIR "/experiments/genomes") / (name + ".yaml");
  GenomeOrigin origin;
  Champion c;
  c.genome = parse_genome(read_file(file, 1 << 20), file.string(), &origin);
  for (const auto& [k, v] : origin) {
    if (k == "experiment") c.experiment = read_experiment_file(file.parent_path() / v);
    if (k == "evaluation_seed") c.seed = std::stoull(v);
    if (k == "fitness") c.fitness = std::stod(v);
  }
  return c;
}

Evaluation evaluated(const Champion& c, const std::vector<std::string>& set, int width = 4) {
  Experiment e = c.experiment;
  apply_overrides(e, set);
  e.model.physics.batch_lanes = width;
  return evaluate(c.genome, e, *first_party_components().parts(e), c.seed);
}

TEST(Perturbation, AnExplicitlyOffSectionIsTheExperimentWithout) {
  const Experiment plain = parse_experiment("format: animat-experiment\nversion: 1\n", "a", ".");
  const Experiment off = parse_experiment(
      "format: animat-experiment\nversion: 1\nperturbation:\n  sensing: all\n  exchange: true\n"
      "  frozen_springs: 0\n  broken_springs: 0\n  dead_cells: 0\n  seed: 0\n"
      "  sensor_noise: 0\n  actuation_noise: 0\n  impulse: 0\n  broken_spring_list: []\n"
      "  frozen_spring_list: []\n  dead_cell_list: []\n  distractor: 0\n  food_speed: 0\n"
      "  food_direction_deg: 0\n  redraw: false\n",
      "b", ".");
  EXPECT_EQ(experiment_values_yaml(plain), experiment_values_yaml(off));
  EXPECT_EQ(experiment_values_yaml(plain).find("\nperturbation:"), std::string::npos);
  Experiment surface = plain;
  apply_overrides(surface, {"perturbation.sensing=surface"});
  EXPECT_NE(experiment_values_yaml(surface).find("perturbation:\n  sensing: surface\n"),
            std::string::npos);
}

TEST(Perturbation, ABadValueNamesItsKey) {
  Experiment e;
  for (const char* bad : {"perturbation.sensing=inside", "perturbation.exchange=sometimes",
                          "perturbation.dead_cells=-1", "perturbation.sensor_noise=-0.5"}) {
    try {
      apply_overrides(e, {bad});
      ADD_FAILURE() << bad << " was taken";
    } catch (const InputError& err) {
      const std::string key = std::string(bad).substr(0, std::string(bad).find('='));
      EXPECT_NE(std::string(err.what()).find(key), std::string::npos) << err.what();
    }
  }
}

TEST(Perturbation, OffTheShippedTurnersKeepTheirRecordedFitness) {
  for (const char* name : {"turner_seed6", "turner_seed8"}) {
    const Champion c = champion(name);
    const Evaluation plain = evaluated(c, {});
    EXPECT_EQ(plain.fitness, c.fitness) << name;
    expect_same(plain,
                evaluated(c, {"perturbation.seed=5", "perturbation.exchange=true",
                              "perturbation.sensing=all", "perturbation.dead_cells=0"}),
                name);
  }
}

// turner_seed8: one of its 12 cells is inside the outline (every cell of turner_seed6 is on it).
TEST(Perturbation, EachChangesATurnersFoodTestsTheSameAtEveryWidth) {
  const Champion c = champion("turner_seed8");
  const Evaluation plain = evaluated(c, {});
  ASSERT_TRUE(plain.viable) << plain.reason;
  for (const std::string set :
       {"perturbation.sensing=surface", "perturbation.exchange=false",
        "perturbation.frozen_springs=4", "perturbation.broken_springs=3",
        "perturbation.dead_cells=3", "perturbation.sensor_noise=0.5",
        "perturbation.actuation_noise=0.2", "perturbation.impulse=0.2",
        "perturbation.dead_cell_list=[0, 1]", "perturbation.broken_spring_list=[2]",
        "perturbation.frozen_spring_list=[0, 1, 2]", "perturbation.distractor=1",
        "perturbation.food_speed=0.02"}) {
    const Evaluation at4 = evaluated(c, {set, "perturbation.seed=2"});
    EXPECT_EQ(at4.displacement, plain.displacement) << set << ": test 1 runs unperturbed";
    EXPECT_TRUE(at4.remaining != plain.remaining || at4.food_steps != plain.food_steps) << set;
    expect_same(at4, evaluated(c, {set, "perturbation.seed=2"}, 1), set + " at width 1");
  }
}

TEST(Perturbation, Box2dHonoursThemToo) {
  Champion c = champion("turner_seed8");
  c.experiment.backend = "box2d";
  c.experiment.model.tests.food_steps = 1500;
  const Evaluation plain = evaluated(c, {});
  ASSERT_TRUE(plain.viable) << plain.reason;
  for (const std::string set : {"perturbation.broken_springs=3", "perturbation.frozen_springs=4",
                                "perturbation.sensing=surface", "perturbation.impulse=0.2",
                                "perturbation.distractor=1", "perturbation.food_speed=0.02"}) {
    const Evaluation hit = evaluated(c, {set});
    EXPECT_TRUE(hit.viable) << set << ": " << hit.reason;
    EXPECT_TRUE(hit.remaining != plain.remaining || hit.food_steps != plain.food_steps) << set;
  }
}

}  // namespace
}  // namespace animat
