// BM_NativeAdultStep: the 32-cell reference adult body, one force evaluation (springs, fluid
// drag, chamber pressure, actuation) and one semi-implicit Euler integration, no sub-steps.
// BM_PlainScalarAdultStep: the same step written plainly (array of structs, one loop per force,
// no precomputation), the yardstick BM_NativeAdultStep is measured against.
// BM_FullStep: one whole simulation step at the default settings (GRN, diffusion, sub-steps).
// BM_FullStepSettings: the same step at other sub-step counts and drag solves, to show what a
// cost target means in settings (docs/benchmarks.md, "Speed targets").
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench/bench_scenes.h"
#include "engine/body/body_file.h"
#include "engine/body/body_simulation.h"
#include "engine/body/body_topology.h"
#include "engine/body/controller_grn.h"
#include "engine/body/controller_waveform.h"
#include "engine/model/force_laws.h"
#include "genome/genome_file.h"
#include "physics_native/native_drag_solve.h"
#include "physics_native/native_forces.h"
#include "physics_native/native_solver.h"

namespace animat {
namespace {

// One sub-step of the default length (h = 1/4): with no sub-steps at all (h = 1) the reference
// body is not stable, and a benchmark of a diverging state measures NaN arithmetic.
void native_adult_step(benchmark::State& state, DragImplicit mode) {
  PhysicsParams p;
  p.drag_solve.mode = mode;
  const BodyState body = reference_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  NativeSolver backend(p);
  backend.set_scene(scene, body);
  const auto table = activation_table(body.num_cells());
  int step = 0;
  for (auto _ : state) {
    backend.set_actuation(0, table[step++ % 60]);
    backend.substep(1.0 / p.substeps);
    benchmark::DoNotOptimize(backend.state(0).x.data());
  }
  state.counters["springs"] = scene.num_springs();
  state.counters["outline"] = static_cast<double>(scene.outline.size());
  state.counters["chambers"] = scene.num_chambers();
}

// The same step as the plain yardstick: each cell's own drag block.
void BM_NativeAdultStep(benchmark::State& state) {
  native_adult_step(state, DragImplicit::kCellBlocks);
}
// The default: drag blocks coupled through the outline edges, solved exactly.
void BM_NativeAdultStepCoupled(benchmark::State& state) {
  native_adult_step(state, DragImplicit::kCoupled);
}

// One force evaluation of the reference adult body (springs, drag with its Jacobian, pressure)
// and actuation in W lanes (physics_native/native_forces.h; W = 1 is the single-body
// backend's); the per-body cost is the time divided by W (the "per_body" counter).
void BM_BatchForceEvaluation(benchmark::State& state) {
  PhysicsParams p;
  const BodyState body = reference_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  const int w = static_cast<int>(state.range(0)), n = body.num_cells();
  NativeForces forces;
  forces.prepare(scene, p, w);
  const auto table = activation_table(n);
  std::vector<double> act(std::size_t(n) * w);
  WorldState s;
  s.resize(n, w);
  for (int i = 0; i < n; ++i)
    for (int l = 0; l < w; ++l) {
      act[i * w + l] = table[7][i];
      s.at(s.x, i, l) = body.x[i];
      s.at(s.y, i, l) = body.y[i];
      s.at(s.vx, i, l) = body.vx[i];
      s.at(s.vy, i, l) = body.vy[i];
    }
  forces.set_actuation(act);
  WorldForces out;
  for (auto _ : state) {
    forces.evaluate(s, out);
    benchmark::DoNotOptimize(out.fx.data());
  }
  state.counters["per_body"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * w,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The coupled implicit-drag solve alone at the drag blocks of a moving body: the outline cycle
// of the reference body (BM_CoupledDragSolve), and a line of 32 cells 16 u apart, all outline
// (BM_LineDragSolve; the paper genome's body is a line).
void coupled_drag_solve(benchmark::State& state, BodyState body) {
  PhysicsParams p;
  BodyScene scene;
  build_adult_topology(body, scene);
  const int n = body.num_cells();
  NativeForces forces;
  forces.prepare(scene, p, 1);
  WorldState s;
  s.resize(n, 1);
  for (int i = 0; i < n; ++i) {
    s.x[i] = body.x[i];
    s.y[i] = body.y[i];
    s.vx[i] = 0.3 * std::sin(1.7 * i);
    s.vy[i] = 0.3 * std::cos(2.3 * i);
  }
  WorldForces f;
  forces.evaluate(s, f);
  std::vector<int> ends_a, ends_b;
  for (int e : scene.outline) {
    ends_a.push_back(scene.springs[e].a);
    ends_b.push_back(scene.springs[e].b);
  }
  DragSolve solve;
  solve.prepare(n, ends_a, ends_b);
  solve.set_lanes(1);
  std::vector<double> dvx(n), dvy(n);
  for (auto _ : state) {
    solve.solve(1.0 / p.substeps / p.cell_mass, true, f, dvx, dvy);
    benchmark::DoNotOptimize(dvx.data());
  }
  state.counters["fill"] = solve.num_fill();
}

void BM_CoupledDragSolve(benchmark::State& state) {
  coupled_drag_solve(state, reference_body());
}

void BM_LineDragSolve(benchmark::State& state) {
  BodyState line;
  for (Eigen::ArrayXd* a : {&line.x, &line.y, &line.vx, &line.vy}) a->setZero(32);
  for (int i = 0; i < 32; ++i) line.x[i] = 16.0 * i;
  coupled_drag_solve(state, line);
}

// The yardstick: the same physics as a first implementation would write it.
namespace plain {

struct Cell {
  double x, y, vx, vy, fx, fy, gxx, gxy, gyy;
};

void step(std::vector<Cell>& cells, const BodyScene& sc, const std::vector<double>& act,
          std::vector<double>& rest, const PhysicsParams& p, double h) {
  for (Cell& c : cells) c.fx = c.fy = c.gxx = c.gxy = c.gyy = 0;
  for (std::size_t e = 0; e < sc.springs.size(); ++e)
    rest[e] = (1 + p.actuation_max * (act[sc.springs[e].a] + act[sc.springs[e].b])) * sc.rest0[e];
  for (std::size_t e = 0; e < sc.springs.size(); ++e) {
    Cell &a = cells[sc.springs[e].a], &b = cells[sc.springs[e].b];
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    const double ux = dx / len, uy = dy / len;
    const double f =
        p.spring_k * (len - rest[e]) + p.spring_c * ((b.vx - a.vx) * ux + (b.vy - a.vy) * uy);
    a.fx += f * ux;
    a.fy += f * uy;
    b.fx -= f * ux;
    b.fy -= f * uy;
  }
  for (int e : sc.outline) {
    Cell &a = cells[sc.springs[e].a], &b = cells[sc.springs[e].b];
    const double dx = b.x - a.x, dy = b.y - a.y, len = std::sqrt(dx * dx + dy * dy);
    const double tx = dx / len, ty = dy / len;
    const double vx = (a.vx + b.vx) / 2, vy = (a.vy + b.vy) / 2;
    const double vt = vx * tx + vy * ty, vn = -vx * ty + vy * tx;
    const double ft = -p.drag_tangential * len * vt * std::abs(vt),
                 fn = -p.drag_normal * len * vn * std::abs(vn);
    const double gt = len / 2 * p.drag_tangential * std::abs(vt),
                 gn = len / 2 * p.drag_normal * std::abs(vn);
    for (Cell* c : {&a, &b}) {
      c->fx += (ft * tx - fn * ty) / 2;
      c->fy += (ft * ty + fn * tx) / 2;
      c->gxx += gt * tx * tx + gn * ty * ty;
      c->gxy += (gt - gn) * tx * ty;
      c->gyy += gt * ty * ty + gn * tx * tx;
    }
  }
  for (int c = 0; c < sc.num_chambers(); ++c) {
    const int begin = sc.chamber_start[c], end = sc.chamber_start[c + 1];
    double area = 0, scale = 0;
    for (int k = begin; k < end; ++k) {
      const Cell &i = cells[sc.chamber_cells[k]],
                 &j = cells[sc.chamber_cells[k + 1 < end ? k + 1 : begin]];
      area += (i.x * j.y - j.x * i.y) / 2;
      scale += rest[sc.chamber_edges[k]] / sc.rest0[sc.chamber_edges[k]] / (end - begin);
    }
    const double target = sc.chamber_area0[c] * scale * scale;
    const double pr = p.pressure_k * (target - area) / target;
    for (int k = begin; k < end; ++k) {
      Cell &i = cells[sc.chamber_cells[k]],
           &j = cells[sc.chamber_cells[k + 1 < end ? k + 1 : begin]];
      const double fx = pr * (j.y - i.y) / 2, fy = -pr * (j.x - i.x) / 2;
      i.fx += fx;
      i.fy += fy;
      j.fx += fx;
      j.fy += fy;
    }
  }
  for (Cell& c : cells) {
    const double hm = h / p.cell_mass;
    const double a = 1 + hm * c.gxx, b = hm * c.gxy, d = 1 + hm * c.gyy;
    const double rx = hm * c.fx, ry = hm * c.fy, det = a * d - b * b;
    c.vx += (d * rx - b * ry) / det;
    c.vy += (a * ry - b * rx) / det;
    c.x += h * c.vx;
    c.y += h * c.vy;
  }
}

}  // namespace plain

void BM_PlainScalarAdultStep(benchmark::State& state) {
  PhysicsParams p;
  const BodyState body = reference_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  std::vector<plain::Cell> cells(body.num_cells());
  for (int i = 0; i < body.num_cells(); ++i) cells[i] = {body.x[i], body.y[i], 0, 0, 0, 0, 0, 0, 0};
  const auto table = activation_table(body.num_cells());
  std::vector<double> rest(scene.num_springs());
  int step = 0;
  for (auto _ : state) {
    plain::step(cells, scene, table[step++ % 60], rest, p, 1.0 / p.substeps);
    benchmark::DoNotOptimize(cells.data());
  }
}

// The reference genome driving the reference body, 200 steps into swimming towards food.
BodySimulation full_step_simulation(const ModelParams& p) {
  const Network net =
      decode(read_genome_file(ANIMAT_SOURCE_DIR "/experiments/genomes/reference_40.yaml"), p.grn);
  const int max_cells = p.development.max_cells;
  BodySimulation sim(
      p, std::make_unique<NativeSolver>(p.physics),
      std::make_unique<GrnController<float>>(net, max_cells, p.diffusion, 3 * max_cells));
  sim.start_adult(reference_body());
  sim.food = FoodParticle{300.0, 100.0};
  for (int s = 0; s < 200; ++s) sim.step();
  return sim;
}

void run_full_steps(benchmark::State& state, const ModelParams& p) {
  BodySimulation sim = full_step_simulation(p);
  for (auto _ : state) {
    if (!sim.step()) state.SkipWithError("the reference body went unstable");
    benchmark::DoNotOptimize(sim.state().x.data());
  }
  state.counters["substeps"] = p.physics.substeps;
}

void BM_FullStep(benchmark::State& state) {
  run_full_steps(state, ModelParams{});
}

// Arguments: sub-steps, and 1 for the cell-block drag solve instead of the coupled one.
void BM_FullStepSettings(benchmark::State& state) {
  ModelParams p;
  p.physics.substeps = static_cast<int>(state.range(0));
  if (state.range(1)) p.physics.drag_solve.mode = DragImplicit::kCellBlocks;
  run_full_steps(state, p);
}

// BM_FullStep with the reference body as every lane of a world (each lane its own GRN, the
// physics stepped together): time per world step, per_body the time per body-step.
void BM_FullStepBatch(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  BodySimulation sim = full_step_simulation(ModelParams{});
  const std::unique_ptr<PhysicsBackend> world = sim.world().new_world();
  world->set_scene(sim.scene(), sim.state(), w);
  std::vector<BodySimulation> lanes;
  lanes.reserve(w);
  for (int l = 0; l < w; ++l) lanes.emplace_back(sim, *world, l);
  for (auto _ : state) {
    for (BodySimulation& l : lanes) l.begin_step();
    world->step();
    for (BodySimulation& l : lanes) l.end_step();
    benchmark::DoNotOptimize(lanes[0].state().x.data());
  }
  if (lanes[0].instability()) state.SkipWithError("the reference body went unstable");
  state.counters["per_body"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * w,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The physics of a batch step alone: the reference body in every lane, actuated as
// BM_NativeAdultStep is, the default integrator (4 sub-steps, coupled drag).
void BM_BatchAdultStep(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const BodyState body = reference_body();
  BodyScene scene;
  build_adult_topology(body, scene);
  NativeSolver batch(PhysicsParams{});
  batch.set_scene(scene, body, w);
  const auto table = activation_table(body.num_cells());
  int step = 0;
  for (auto _ : state) {
    for (int l = 0; l < w; ++l) batch.set_actuation(l, table[step % 60]);
    ++step;
    batch.step();
    benchmark::DoNotOptimize(batch.state(0).x.data());
  }
  state.counters["per_body"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * w,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_NativeAdultStep);
BENCHMARK(BM_NativeAdultStepCoupled);
BENCHMARK(BM_CoupledDragSolve);
BENCHMARK(BM_LineDragSolve);
BENCHMARK(BM_BatchForceEvaluation)->ArgName("width")->Arg(1)->Arg(4)->Arg(8)->Arg(16);
BENCHMARK(BM_PlainScalarAdultStep);
BENCHMARK(BM_FullStep);
BENCHMARK(BM_FullStepBatch)->ArgName("width")->Arg(1)->Arg(4)->Arg(8);
BENCHMARK(BM_BatchAdultStep)->ArgName("width")->Arg(1)->Arg(4)->Arg(8);
BENCHMARK(BM_FullStepSettings)
    ->ArgNames({"substeps", "cell_blocks"})
    ->ArgsProduct({{2, 3, 4, 8}, {0}})
    ->Args({4, 1});

}  // namespace
}  // namespace animat
