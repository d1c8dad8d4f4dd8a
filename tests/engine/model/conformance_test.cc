// One conformance suite run against every physics backend through the PhysicsBackend
// interface: the checks of docs/model.md section 14 and the random-genome development test. Each
// backend states its tolerances here, with the reason.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "engine/body/controller_grn.h"
#include "genome/genome_random.h"
#include "physics_box2d/box2d_backend.h"
#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

struct BackendCase {
  std::string name;
  std::function<std::unique_ptr<PhysicsBackend>(const PhysicsParams&)> make;
  int substeps;             // sub-steps at which this backend is stable on these scenes
  double momentum;          // relative momentum drift over 10,000 steps without drag
  double centre;            // u, drift of the centre of mass of a body at rest
  double symmetry;          // u, worst mirror asymmetry over 5,000 steps
  int development_genomes;  // random genomes developed (fewer where a step costs more)
};

void PrintTo(const BackendCase& c, std::ostream* os) {
  *os << c.name;
}

const BackendCase kBackends[] = {
    // Double precision, internal forces cancel to round-off at every sub-step.
    {"native", [](const PhysicsParams& p) { return std::make_unique<NativeSolver>(p); }, 4, 1e-9,
     1e-9, 1e-9, 1000},
    // Box2D works in float (6e-8 relative) and integrates the drag explicitly: 16 sub-steps.
    // Each cell's force and velocity update rounds to float, so internal forces no longer
    // cancel exactly; with a periodic pulsation the rounding pattern repeats every cycle and the
    // drift adds up coherently (measured over 10,000 steps = 160,000 Box2D steps: momentum 1.4e-3
    // relative, centre of mass of a body at rest 0.47 u, i.e. 0.7 % of its 69 u length). Its
    // joint solver visits joints in sequence, so mirror images are updated in different orders
    // (measured asymmetry 8.8e-4 u).
    {"box2d", [](const PhysicsParams& p) { return make_box2d_backend(p); }, 16, 5e-3, 1.0, 1e-2,
     200},
};

class Conformance : public ::testing::TestWithParam<BackendCase> {
 protected:
  ModelParams params(ModelParams p = {}) const {
    p.physics.substeps = p.physics.box2d.substeps = GetParam().substeps;
    return p;
  }
  BodySimulation sim(const ModelParams& p, const WaveformParams& w, const BodyState& body) const {
    BodySimulation s(p, GetParam().make(p.physics),
                     std::make_unique<WaveformController>(w, p.development.max_cells));
    s.start_adult(body);
    return s;
  }
};

TEST_P(Conformance, MomentumConservedWithoutDrag) {
  BodyState body = tapered_body();
  Rng rng(601);
  for (int i = 0; i < body.num_cells(); ++i) {
    body.vx[i] = 0.05 + rng.uniform(-0.02, 0.02);
    body.vy[i] = -0.03 + rng.uniform(-0.02, 0.02);
  }
  BodySimulation s = sim(params(no_drag()), pulsation(0.15), body);
  const double px0 = s.state().vx.sum(), py0 = s.state().vy.sum();
  for (int k = 0; k < 10000; ++k) ASSERT_TRUE(s.step());
  const double err =
      std::hypot(s.state().vx.sum() - px0, s.state().vy.sum() - py0) / std::hypot(px0, py0);
  RecordProperty("momentum_drift", std::to_string(err));
  EXPECT_LE(err, GetParam().momentum);
}

TEST_P(Conformance, CentreOfMassOfABodyAtRestNeverMoves) {
  BodySimulation s = sim(params(no_drag()), pulsation(0.15), tapered_body());
  const double cx = centre_x(s.state()), cy = centre_y(s.state());
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {
    ASSERT_TRUE(s.step());
    worst = std::max(worst, std::hypot(centre_x(s.state()) - cx, centre_y(s.state()) - cy));
  }
  RecordProperty("centre_drift", std::to_string(worst));
  EXPECT_LE(worst, GetParam().centre);
}

TEST_P(Conformance, MirrorSymmetricBodyStaysOnItsAxis) {
  const BodyState body = tapered_body();
  BodySimulation s = sim(params(), pulsation(0.15), body);
  std::vector<int> mirror(body.num_cells());
  for (int i = 0; i < body.num_cells(); ++i)
    for (int j = 0; j < body.num_cells(); ++j)
      if (body.x[i] == body.x[j] && std::abs(body.y[i] + body.y[j]) < 1e-12) mirror[i] = j;
  double worst = 0.0;
  for (int k = 0; k < 5000; ++k) {
    ASSERT_TRUE(s.step());
    const StateView st = s.state();
    worst = std::max(worst, std::abs(centre_y(st)));
    for (int i = 0; i < st.num_cells(); ++i)
      worst = std::max(worst, std::abs(st.y[i] + st.y[mirror[i]]));
  }
  RecordProperty("asymmetry", std::to_string(worst));
  EXPECT_LE(worst, GetParam().symmetry);
  EXPECT_GT(std::abs(centre_x(s.state()) - centre_x(body)), 1.0);
}

TEST_P(Conformance, PulsationSwimsTowardThePointedOrTheBluntEnd) {
  const BodyState body = slender_body();
  for (double rise : {0.15, 0.85}) {
    BodySimulation s = sim(params(), pulsation(rise, 20.0), body);
    for (int k = 0; k < 5000; ++k) ASSERT_TRUE(s.step());
    const double moved = centre_x(s.state()) - centre_x(body);
    RecordProperty(rise < 0.5 ? "fast_expansion_dx" : "slow_expansion_dx", std::to_string(moved));
    if (rise < 0.5) {
      EXPECT_GE(moved, length_x(body));
    } else {
      EXPECT_LE(moved, -length_x(body));
    }
  }
}

TEST_P(Conformance, SnapshotRestoreReplaysExactly) {
  BodySimulation s = sim(params(), pulsation(0.15), tapered_body());
  for (int k = 0; k < 50; ++k) s.step();
  const SimulationSnapshot snap = s.snapshot();
  for (int k = 0; k < 100; ++k) s.step();
  const BodyState first = s.state().copy();
  s.restore(snap);
  for (int k = 0; k < 100; ++k) s.step();
  EXPECT_TRUE((s.state().x == first.x).all() && (s.state().y == first.y).all());
}

// Random genomes develop for 2,000 steps: no crash, no NaN, at most 32 cells; a run the guard
// stops carries its reason.
TEST_P(Conformance, RandomGenomesDevelopSafely) {
  const ModelParams p = params();
  int multicellular = 0, unstable = 0;
  for (int i = 0; i < GetParam().development_genomes; ++i) {
    Rng rng(derive_seed(602, {static_cast<std::uint64_t>(i)}));
    const Network net = decode(random_genome(RandomGenomeParams{}, rng), p.grn);
    BodySimulation s(p, GetParam().make(p.physics),
                     std::make_unique<GrnController<float>>(net, 32, p.diffusion, 96));
    s.start_zygote();
    const bool ok = s.develop();
    ASSERT_LE(s.num_cells(), 32);
    multicellular += s.num_cells() > 1;
    if (!ok) {
      ++unstable;
      ASSERT_TRUE(s.instability().has_value());
      continue;
    }
    const StateView st = s.state();
    ASSERT_TRUE(st.x.allFinite() && st.y.allFinite() && st.vx.allFinite() && st.vy.allFinite())
        << i;
  }
  RecordProperty("multicellular", multicellular);
  RecordProperty("unstable", unstable);
  EXPECT_GT(multicellular, 0);
}

INSTANTIATE_TEST_SUITE_P(Backends, Conformance, ::testing::ValuesIn(kBackends),
                         [](const ::testing::TestParamInfo<BackendCase>& i) {
                           return i.param.name;
                         });

}  // namespace
}  // namespace animat
