// The adult step loop never allocates: global operator new is counted while it runs.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "engine/body/controller_grn.h"
#include "genome/genome_random.h"
#include "tests/engine/body/sim_helpers.h"

namespace {
std::atomic<long> g_allocations{0};
std::atomic<bool> g_counting{false};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace animat {
namespace {

using namespace animat::test;

long allocations_during(BodySimulation& sim, int steps) {
  g_allocations = 0;
  g_counting = true;
  for (int s = 0; s < steps; ++s) sim.step();
  g_counting = false;
  return g_allocations;
}

TEST(Allocation, AdultStepsDoNotAllocate) {
  for (Integrator integ :
       {Integrator::kSemiImplicitEuler, Integrator::kVelocityVerlet, Integrator::kRk4}) {
    ModelParams p;
    p.physics.integrator = integ;
    p.physics.substeps = 16;
    Rng rng(501);
    const Network net = decode(random_genome(RandomGenomeParams{}, rng), p.grn);
    BodySimulation sim(p, std::make_unique<NativeSolver>(p.physics),
                       std::make_unique<GrnController<float>>(net, 32, p.diffusion, 96));
    sim.start_adult(tapered_body());
    sim.food = FoodParticle{300, 50};
    for (int s = 0; s < 10; ++s) sim.step();
    EXPECT_EQ(allocations_during(sim, 500), 0) << static_cast<int>(integ);
  }
}

// Every perturbation on at once: its draws and edits are done in perturb(), not in the steps.
TEST(Allocation, PerturbedStepsDoNotAllocate) {
  ModelParams p;
  Rng rng(501);
  const Network net = decode(random_genome(RandomGenomeParams{}, rng), p.grn);
  BodySimulation sim(p, std::make_unique<NativeSolver>(p.physics),
                     std::make_unique<GrnController<float>>(net, 32, p.diffusion, 96));
  sim.start_adult(tapered_body());
  PerturbationParams pp;
  pp.sensing = Sensing::kSurface;
  pp.exchange = false;
  pp.frozen_springs = 3;
  pp.broken_springs = 2;
  pp.dead_cells = 2;
  pp.sensor_noise = 0.1;
  pp.actuation_noise = 0.1;
  sim.perturb(pp);
  sim.food = FoodParticle{300, 50};
  for (int s = 0; s < 10; ++s) sim.step();
  EXPECT_EQ(allocations_during(sim, 500), 0);
}

TEST(Allocation, WaveformDrivenStepsDoNotAllocate) {
  BodySimulation sim = waveform_sim(ModelParams{}, pulsation(0.15), tapered_body());
  for (int s = 0; s < 10; ++s) sim.step();
  EXPECT_EQ(allocations_during(sim, 500), 0);
}

// The allocation counter itself works.
TEST(Allocation, CounterSeesAnAllocation) {
  g_allocations = 0;
  g_counting = true;
  auto* v = new std::vector<int>(100);
  g_counting = false;
  delete v;
  EXPECT_GE(g_allocations, 1);
}

}  // namespace
}  // namespace animat
