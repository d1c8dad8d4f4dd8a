// The physical checks of docs/model.md section 14 on the native backend, for every integrator,
// on a body stepped alone and as a lane of a world of three (the conformance suite runs them, and
// the swimming check, on every backend at its defaults).
#include <gtest/gtest.h>

#include <cmath>

#include <memory>
#include <vector>
#include "base/rng.h"

#include "tests/engine/body/sim_helpers.h"

namespace animat {
namespace {

using namespace animat::test;

// A simulation stepped alone, or as the middle lane of a world of three.
class Stepped {
 public:
  Stepped(BodySimulation sim, bool lanes) : sim_(std::move(sim)) {
    if (!lanes) return;
    world_ = sim_.world().new_world();
    world_->set_scene(sim_.scene(), sim_.state(), 3);
    lanes_.reserve(3);
    for (int i = 0; i < 3; ++i) lanes_.emplace_back(sim_, *world_, i);
  }
  bool step() {
    if (lanes_.empty()) return sim_.step();
    for (BodySimulation& l : lanes_) l.begin_step();
    world_->step();
    for (BodySimulation& l : lanes_) l.end_step();
    return !lanes_[1].instability();
  }
  const BodySimulation& sim() const { return lanes_.empty() ? sim_ : lanes_[1]; }

 private:
  BodySimulation sim_;
  std::unique_ptr<PhysicsBackend> world_;
  std::vector<BodySimulation> lanes_;
};

const Integrator kAll[] = {Integrator::kSemiImplicitEuler, Integrator::kVelocityVerlet,
                           Integrator::kRk4};

double momentum_x(const StateView& s) {
  return s.vx.sum();
}  // unit masses
double momentum_y(const StateView& s) {
  return s.vy.sum();
}

// No drag: springs, pressure and actuation are internal, so momentum is conserved.
TEST(NativeInvariants, MomentumConservedWithoutDrag) {
  for (const bool batched : {false, true}) {
    for (Integrator integ : kAll) {
      ModelParams p = no_drag();
      p.physics.integrator = integ;
      BodyState body = tapered_body();
      Rng rng(101);
      for (int i = 0; i < body.num_cells(); ++i) {
        body.vx[i] = 0.05 + rng.uniform(-0.02, 0.02);
        body.vy[i] = -0.03 + rng.uniform(-0.02, 0.02);
      }
      Stepped run(waveform_sim(p, pulsation(0.15), body), batched);
      const BodySimulation& sim = run.sim();
      const double px0 = momentum_x(sim.state()), py0 = momentum_y(sim.state());
      const double p0 = std::hypot(px0, py0);
      for (int s = 0; s < 10000; ++s) ASSERT_TRUE(run.step());
      const double err =
          std::hypot(momentum_x(sim.state()) - px0, momentum_y(sim.state()) - py0) / p0;
      EXPECT_LE(err, 1e-9) << static_cast<int>(integ) << (batched ? " batched" : "");
      RecordProperty("relative_momentum_error_" + std::to_string(static_cast<int>(integ)),
                     std::to_string(err));
    }
  }
}

TEST(NativeInvariants, CentreOfMassOfABodyAtRestNeverMoves) {
  for (const bool batched : {false, true}) {
    for (Integrator integ : kAll) {
      ModelParams p = no_drag();
      p.physics.integrator = integ;
      Stepped run(waveform_sim(p, pulsation(0.15), tapered_body()), batched);
      const BodySimulation& sim = run.sim();
      const double cx = centre_x(sim.state()), cy = centre_y(sim.state());
      double worst = 0.0;
      for (int s = 0; s < 10000; ++s) {
        ASSERT_TRUE(run.step());
        worst = std::max(worst, std::hypot(centre_x(sim.state()) - cx, centre_y(sim.state()) - cy));
      }
      EXPECT_LE(worst, 1e-9) << static_cast<int>(integ) << (batched ? " batched" : "");
    }
  }
}

double spring_energy(const BodySimulation& sim) {
  const StateView s = sim.state();
  double e = 0.5 * (s.vx.square().sum() + s.vy.square().sum());
  for (int k = 0; k < sim.scene().num_springs(); ++k) {
    const Edge& sp = sim.scene().springs[k];
    const double len = std::hypot(s.x[sp.b] - s.x[sp.a], s.y[sp.b] - s.y[sp.a]);
    e += 0.5 * 0.5 * (len - sim.rest_lengths()[k]) * (len - sim.rest_lengths()[k]);
  }
  return e;
}

// No drag, no pressure, no actuation: without damping the energy stays; with it, it decays.
TEST(NativeInvariants, SpringEnergyDecaysOnlyThroughDamping) {
  for (const bool batched : {false, true}) {
    for (double damping : {0.0, 0.2}) {
      ModelParams p = no_drag();
      p.physics.pressure_k = 0.0;
      p.physics.spring_c = damping;
      // RK4 at h = 1/64: its own numerical dissipation, ~(h w)^6 / 144 per sub-step, is far below
      // 1e-6.
      p.physics.integrator = Integrator::kRk4;
      p.physics.substeps = 64;
      WaveformParams still;
      still.amplitude = 0.0;
      BodyState body = tapered_body();
      Rng rng(102);
      for (int i = 0; i < body.num_cells(); ++i) {
        body.vx[i] = rng.uniform(-0.5, 0.5);
        body.vy[i] = rng.uniform(-0.5, 0.5);
      }
      Stepped run(waveform_sim(p, still, body), batched);
      const BodySimulation& sim = run.sim();
      const double e0 = spring_energy(sim);
      double prev = e0;
      for (int s = 0; s < 2000; ++s) {
        ASSERT_TRUE(run.step());
        const double e = spring_energy(sim);
        if (damping > 0) {
          ASSERT_LE(e, prev * (1 + 1e-12)) << "step " << s;
        }
        prev = e;
      }
      if (damping == 0.0) {
        EXPECT_NEAR(prev / e0, 1.0, 1e-6) << "energy " << e0 << " -> " << prev;
      } else {
        EXPECT_LT(prev, 0.5 * e0);
      }
    }
  }
}

// Mirror-symmetric body (about the x axis), uniform actuation: nothing can leave the axis.
TEST(NativeInvariants, MirrorSymmetricBodyStaysOnItsAxis) {
  for (const bool batched : {false, true}) {
    for (Integrator integ : kAll) {
      ModelParams p;
      p.physics.integrator = integ;
      // Explicit integrators need shorter sub-steps than the default for the quadratic drag.
      if (integ != Integrator::kSemiImplicitEuler) p.physics.substeps = 16;
      Stepped run(waveform_sim(p, pulsation(0.15), tapered_body()), batched);
      const BodySimulation& sim = run.sim();
      const BodyState s0 = sim.state().copy();
      // The mirror image of each cell: same x, opposite y.
      std::vector<int> mirror(s0.num_cells());
      for (int i = 0; i < s0.num_cells(); ++i)
        for (int j = 0; j < s0.num_cells(); ++j)
          if (s0.x[i] == s0.x[j] && std::abs(s0.y[i] + s0.y[j]) < 1e-12) mirror[i] = j;
      double worst = 0.0;
      for (int step = 0; step < 5000; ++step) {
        ASSERT_TRUE(run.step());
        const StateView s = sim.state();
        worst = std::max(worst, std::abs(centre_y(s)));
        for (int i = 0; i < s.num_cells(); ++i)
          worst = std::max(
              {worst, std::abs(s.y[i] + s.y[mirror[i]]), std::abs(s.x[i] - s.x[mirror[i]])});
      }
      EXPECT_LE(worst, 1e-9) << static_cast<int>(integ) << (batched ? " batched" : "");
      EXPECT_GT(std::abs(centre_x(sim.state()) - centre_x(s0)), 1.0);  // it did swim
    }
  }
}

}  // namespace
}  // namespace animat
