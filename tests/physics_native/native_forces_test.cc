// Each force source alone, against values computed by hand, and the drag Jacobian against
// finite differences.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/rng.h"
#include "engine/model/force_laws.h"
#include "tests/engine/body/sim_helpers.h"
#include "tests/physics_native/reference_forces.h"

namespace animat {
namespace {

using namespace animat::test;

BodyState two_cells(double dx, double dy) {
  BodyState s;
  s.resize(2);
  s.x << 0.0, dx;
  s.y << 0.0, dy;
  s.vx.setZero();
  s.vy.setZero();
  return s;
}

// Runs one source, add(ws, f), on a scene through a fresh workspace.
template <typename Add>
ForceBuffer source_of(const BodyScene& sc, const BodyState& s, Add add) {
  ForceWorkspace ws;
  ws.prepare(sc);
  update_edge_geometry(s, ws);
  ForceBuffer f;
  f.resize(s.num_cells());
  add(ws, f);
  return f;
}
ForceBuffer springs_of(const BodyScene& sc, std::span<const double> rest, const PhysicsParams& p,
                       const BodyState& s) {
  return source_of(
      sc, s, [&](ForceWorkspace& ws, ForceBuffer& f) { add_spring_forces(rest, p, s, ws, f); });
}
ForceBuffer drag_of(const BodyScene& sc, const PhysicsParams& p, const BodyState& s,
                    DragJacobian* j = nullptr) {
  return source_of(sc, s,
                   [&](ForceWorkspace& ws, ForceBuffer& f) { add_fluid_drag(p, s, ws, f, j); });
}
ForceBuffer pressure_of(const BodyScene& sc, std::span<const double> rest, const PhysicsParams& p,
                        const BodyState& s) {
  return source_of(
      sc, s, [&](ForceWorkspace& ws, ForceBuffer& f) { add_chamber_pressure(rest, p, s, ws, f); });
}

BodyScene one_spring(double rest) {
  BodyScene sc;
  sc.num_cells = 2;
  sc.springs = {{0, 1}};
  sc.rest0 = {rest};
  return sc;
}

TEST(NativeForces, StretchedSpringPullsEndsTogether) {
  PhysicsParams p;
  const BodyState s = two_cells(12.0, 16.0);  // length 20
  const std::vector<double> rest = {16.0};
  const ForceBuffer f = springs_of(one_spring(16.0), rest, p, s);
  // |f| = k (20 - 16) = 2 along (0.6, 0.8)
  EXPECT_NEAR(f.fx[0], 2.0 * 0.6, 1e-15);
  EXPECT_NEAR(f.fy[0], 2.0 * 0.8, 1e-15);
  EXPECT_NEAR(f.fx[1], -2.0 * 0.6, 1e-15);
  EXPECT_NEAR(f.fy[1], -2.0 * 0.8, 1e-15);
}

TEST(NativeForces, SpringDampingOpposesRelativeVelocityAlongTheEdge) {
  PhysicsParams p;
  BodyState s = two_cells(16.0, 0.0);
  s.vx << -1.0, 1.0;  // separating at 2 u/step
  s.vy << 5.0, -5.0;  // transverse: no damping
  const std::vector<double> rest = {16.0};
  const ForceBuffer f = springs_of(one_spring(16.0), rest, p, s);
  EXPECT_NEAR(f.fx[0], p.spring_c * 2.0, 1e-15);
  EXPECT_NEAR(f.fx[1], -p.spring_c * 2.0, 1e-15);
  EXPECT_EQ(f.fy[0], 0.0);
}

TEST(NativeForces, ZeroLengthSpringExertsNothing) {
  const std::vector<double> rest = {16.0};
  const ForceBuffer f = springs_of(one_spring(16.0), rest, PhysicsParams{}, two_cells(0, 0));
  EXPECT_EQ(f.fx[0], 0.0);
  EXPECT_EQ(f.fy[1], 0.0);
}

TEST(NativeForces, FluidDragIsQuadraticAndAnisotropic) {
  PhysicsParams p;
  BodyScene sc = one_spring(10.0);
  sc.outline = {0};
  BodyState s = two_cells(10.0, 0.0);  // edge along x, length 10
  s.vy << 2.0, 2.0;                    // normal motion
  ForceBuffer f = drag_of(sc, p, s);
  EXPECT_NEAR(f.fy[0], -0.5 * p.drag_normal * 10.0 * 4.0, 1e-12);
  EXPECT_NEAR(f.fy[1], f.fy[0], 1e-15);
  EXPECT_NEAR(f.fx[0], 0.0, 1e-15);
  s.vy.setZero();
  s.vx << -3.0, -3.0;  // tangential motion
  f = drag_of(sc, p, s);
  EXPECT_NEAR(f.fx[0], 0.5 * p.drag_tangential * 10.0 * 9.0, 1e-12);
  EXPECT_NEAR(f.fy[0], 0.0, 1e-15);
}

TEST(NativeForces, DragOnlyOnOutlineEdges) {
  BodyScene sc = one_spring(10.0);  // outline empty: an interior edge
  BodyState s = two_cells(10.0, 0.0);
  s.vy << 2.0, 2.0;
  EXPECT_EQ(drag_of(sc, PhysicsParams{}, s).fy[0], 0.0);
}

TEST(NativeForces, DevelopmentDragIsQuadratic) {
  PhysicsParams p;
  BodyState s = two_cells(10.0, 0.0);
  s.vx << 3.0, 0.0;
  s.vy << 4.0, 0.0;
  ForceBuffer f;
  f.resize(2);
  add_development_drag(p, s, f);
  EXPECT_NEAR(f.fx[0], -p.dev_drag * 5.0 * 3.0, 1e-12);
  EXPECT_NEAR(f.fy[0], -p.dev_drag * 5.0 * 4.0, 1e-12);
  EXPECT_EQ(f.fx[1], 0.0);
}

// A square chamber of side 10 at A0 = 100: compressed to side 9 it pushes every edge outward.
TEST(NativeForces, CompressedChamberPushesOutwardWithZeroNetForce) {
  PhysicsParams p;
  BodyState s;
  s.resize(4);
  s.x << 0, 9, 9, 0;
  s.y << 0, 0, 9, 9;
  s.vx.setZero();
  s.vy.setZero();
  BodyScene sc;
  sc.num_cells = 4;
  sc.springs = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};
  sc.rest0 = {10, 10, 10, 10};
  sc.chamber_start = {0, 4};
  sc.chamber_cells = {0, 1, 2, 3};
  sc.chamber_edges = {0, 1, 2, 3};
  sc.chamber_area0 = {100.0};
  ForceBuffer f = pressure_of(sc, sc.rest0, p, s);
  const double pressure = p.pressure_k * (100.0 - 81.0) / 100.0;
  // Cell 0 gets half of edge 0->1's push (0, -9 p) and half of edge 3->0's push (-9 p, 0).
  EXPECT_NEAR(f.fx[0], -0.5 * pressure * 9.0, 1e-12);
  EXPECT_NEAR(f.fy[0], -0.5 * pressure * 9.0, 1e-12);
  EXPECT_NEAR(f.fx[2], 0.5 * pressure * 9.0, 1e-12);
  EXPECT_NEAR(f.fx.sum(), 0.0, 1e-12);
  EXPECT_NEAR(f.fy.sum(), 0.0, 1e-12);
  // Actuated rest lengths 10 % longer raise the target area by 1.21.
  const std::vector<double> longer = {11, 11, 11, 11};
  f = pressure_of(sc, longer, p, s);
  EXPECT_NEAR(f.fx[2], 0.5 * p.pressure_k * (121.0 - 81.0) / 121.0 * 9.0, 1e-12);
}

TEST(NativeForces, ActuationFollowsThePaper) {
  BodyScene sc = one_spring(20.0);
  PhysicsParams p;
  const std::vector<double> act = {0.5, -0.25};  // e - c of each end
  std::vector<double> rest(1);
  actuated_rest_lengths(sc, act, p, rest);
  EXPECT_NEAR(rest[0], (1.0 + 0.2 * 0.25) * 20.0, 1e-12);
}

// G = -dF/dv (own-velocity block) of both drags against central differences.
TEST(NativeForces, DragJacobianMatchesFiniteDifferences) {
  PhysicsParams p;
  p.drag_tangential = 0.3;  // comparable terms, so both are checked
  const BodyState body = tapered_body();
  BodyScene sc;
  build_adult_topology(body, sc);
  for (bool development : {false, true}) {
    Rng rng(development ? 5 : 6);
    BodyState s = body;
    for (int i = 0; i < s.num_cells(); ++i) {
      s.vx[i] = rng.uniform(-1, 1);
      s.vy[i] = rng.uniform(-1, 1);
    }
    auto force = [&](const BodyState& st, DragJacobian* j) {
      if (!development) return drag_of(sc, p, st, j);
      ForceBuffer f;
      f.resize(st.num_cells());
      add_development_drag(p, st, f, j);
      return f;
    };
    DragJacobian jac;
    jac.resize(s.num_cells());
    force(s, &jac);
    const double eps = 1e-6;
    for (int i = 0; i < s.num_cells(); ++i) {
      BodyState a = s, b = s;
      a.vx[i] += eps;
      b.vx[i] -= eps;
      const ForceBuffer fa = force(a, nullptr), fb = force(b, nullptr);
      EXPECT_NEAR(-(fa.fx[i] - fb.fx[i]) / (2 * eps), jac.xx[i], 1e-6) << i;
      EXPECT_NEAR(-(fa.fy[i] - fb.fy[i]) / (2 * eps), jac.xy[i], 1e-6) << i;
      a = s;
      b = s;
      a.vy[i] += eps;
      b.vy[i] -= eps;
      const ForceBuffer ga = force(a, nullptr), gb = force(b, nullptr);
      EXPECT_NEAR(-(ga.fy[i] - gb.fy[i]) / (2 * eps), jac.yy[i], 1e-6) << i;
    }
  }
}

TEST(NativeForces, InternalForcesSumToZero) {
  const BodyState body = tapered_body();
  BodyScene sc;
  build_adult_topology(body, sc);
  Rng rng(7);
  const BodyState s = perturbed(body, rng);
  std::vector<double> rest(sc.rest0);
  for (double& r : rest) r *= rng.uniform(0.7, 1.3);
  ForceBuffer f = springs_of(sc, rest, PhysicsParams{}, s);
  const ForceBuffer fp = pressure_of(sc, rest, PhysicsParams{}, s);
  f.fx += fp.fx;
  f.fy += fp.fy;
  EXPECT_NEAR(f.fx.sum(), 0.0, 1e-12);
  EXPECT_NEAR(f.fy.sum(), 0.0, 1e-12);
  EXPECT_GT(f.fx.abs().sum(), 1.0);  // and they are not all zero
}

}  // namespace
}  // namespace animat

namespace animat {
namespace {

// The fused hot path computes the same total force and drag Jacobian as the per-source laws,
// with register lookups (up to 32 cells) and with the plain gather (more cells).
TEST(NativeForces, FusedTotalEqualsTheSumOfSources) {
  using namespace animat::test;
  using test::ForceSources;
  const int wide[] = {8, 8, 8, 8, 8};
  for (bool development : {false, true}) {
    for (const BodyState& body : {tapered_body(), rows_body(wide, 16.0)}) {
      BodyScene sc;
      build_adult_topology(body, sc);
      BodyFaces faces;
      if (development) build_development_topology(body, PhysicsParams{}, sc, faces);
      Rng rng(development ? 8 : 9);
      std::vector<double> rest(sc.rest0);
      for (double& r : rest) r *= rng.uniform(0.7, 1.3);
      const BodyState s = perturbed(body, rng);
      ForceSources sources;
      DragJacobian j1, j2;
      j1.resize(s.num_cells());
      reference_forces(sc, rest, PhysicsParams{}, s, sources, &j1);
      ForceBuffer total;
      solver_forces(sc, rest, PhysicsParams{}, s, total, &j2);
      const double scale = sources.total.fx.abs().maxCoeff() + sources.total.fy.abs().maxCoeff();
      EXPECT_GT(scale, 0.1);
      EXPECT_LE((total.fx - sources.total.fx).abs().maxCoeff(), 1e-12 * scale) << development;
      EXPECT_LE((total.fy - sources.total.fy).abs().maxCoeff(), 1e-12 * scale) << development;
      EXPECT_LE((j1.xx - j2.xx).abs().maxCoeff() + (j1.xy - j2.xy).abs().maxCoeff() +
                    (j1.yy - j2.yy).abs().maxCoeff(),
                1e-12 * (1 + j1.xx.abs().maxCoeff()));
      // Every source of the phase took part.
      EXPECT_GT((development ? sources.dev_drag : sources.pressure).fx.abs().maxCoeff(), 0.0);
    }
  }
}

}  // namespace
}  // namespace animat

#include <Eigen/Dense>

#include "physics_native/native_drag_solve.h"

namespace animat {
namespace {

// The coupled implicit-drag system as the solver solves it (block elimination in the order
// prepared for the topology) against a dense LDLT solve of the assembled 2n x 2n matrix, and
// the cell-block solution, which must differ from it.
void check_drag_solve_against_dense(const BodyState& body) {
  BodyScene sc;
  build_adult_topology(body, sc);
  PhysicsParams p;
  NativeForces forces;
  forces.prepare(sc, p, 1);
  Rng rng(10);
  WorldState s;
  s.resize(body.num_cells(), 1);
  for (int i = 0; i < body.num_cells(); ++i) {
    s.x[i] = body.x[i];
    s.y[i] = body.y[i];
    s.vx[i] = rng.uniform(-1, 1);
    s.vy[i] = rng.uniform(-1, 1);
  }
  WorldForces f;
  forces.evaluate(s, f);
  const double hm = 0.5;
  const int n = body.num_cells();

  Eigen::MatrixXd a = Eigen::MatrixXd::Identity(2 * n, 2 * n);
  for (int i = 0; i < n; ++i) {
    a(2 * i, 2 * i) += hm * f.gxx[i];
    a(2 * i, 2 * i + 1) += hm * f.gxy[i];
    a(2 * i + 1, 2 * i) += hm * f.gxy[i];
    a(2 * i + 1, 2 * i + 1) += hm * f.gyy[i];
  }
  std::vector<int> ends_a, ends_b;
  for (std::size_t k = 0; k < sc.outline.size(); ++k) {
    const int i = sc.springs[sc.outline[k]].a, j = sc.springs[sc.outline[k]].b;
    ends_a.push_back(i);
    ends_b.push_back(j);
    for (auto [r, c] : {std::pair{i, j}, std::pair{j, i}}) {
      a(2 * r, 2 * c) += hm * f.oxx[k];
      a(2 * r, 2 * c + 1) += hm * f.oxy[k];
      a(2 * r + 1, 2 * c) += hm * f.oxy[k];
      a(2 * r + 1, 2 * c + 1) += hm * f.oyy[k];
    }
  }
  Eigen::VectorXd rhs(2 * n);
  for (int i = 0; i < n; ++i) {
    rhs[2 * i] = hm * f.fx[i];
    rhs[2 * i + 1] = hm * f.fy[i];
  }
  const Eigen::VectorXd ref = a.ldlt().solve(rhs);

  DragSolve solve;
  solve.prepare(n, ends_a, ends_b);
  solve.set_lanes(1);
  std::vector<double> dx(n), dy(n);
  solve.solve(hm, true, f, dx, dy);
  double worst = 0, scale = ref.cwiseAbs().maxCoeff();
  for (int i = 0; i < n; ++i)
    worst = std::max({worst, std::abs(dx[i] - ref[2 * i]), std::abs(dy[i] - ref[2 * i + 1])});
  EXPECT_LE(worst, 1e-12 * scale) << n << " cells";
  // The coupling matters: the cell-block solution differs.
  solve.solve(hm, false, f, dx, dy);
  double diff = 0;
  for (int i = 0; i < n; ++i) diff = std::max(diff, std::abs(dx[i] - ref[2 * i]));
  EXPECT_GT(diff, 1e-3 * scale) << n << " cells";
}

BodyState with_cells(BodyState b, std::initializer_list<std::pair<double, double>> cells) {
  const int n = b.num_cells();
  for (Eigen::ArrayXd* v : {&b.x, &b.y, &b.vx, &b.vy})
    v->conservativeResize(n + static_cast<int>(cells.size()));
  int i = n;
  for (const auto& [x, y] : cells) {
    b.x[i] = x, b.y[i] = y, b.vx[i] = 0, b.vy[i] = 0;
    ++i;
  }
  return b;
}

// Rings of every length from 3 to 33: the cells of a slightly irregular convex polygon, whose
// outline is the polygon.
TEST(NativeDragSolve, RingsOfEveryLengthAreSolvedExactly) {
  for (int m = 3; m <= 33; ++m) {
    BodyState b;
    b.resize(m);
    for (int i = 0; i < m; ++i) {
      const double angle = 2 * std::numbers::pi * (i + 0.1 * std::sin(3.0 * i)) / m;
      b.x[i] = 40 * std::cos(angle);
      b.y[i] = 30 * std::sin(angle);
    }
    check_drag_solve_against_dense(b);
  }
}

// Lines of every length from 2 to 33 cells (the paper genome grows into a line).
TEST(NativeDragSolve, LinesOfEveryLengthAreSolvedExactly) {
  for (int m = 2; m <= 33; ++m) {
    const int row[] = {m};
    check_drag_solve_against_dense(rows_body(row, 16.0));
  }
}

TEST(NativeDragSolve, RingsWithTailsAndTwoRingsAreSolvedExactly) {
  check_drag_solve_against_dense(test::tapered_body());
  // A tail of three cells beyond the pointed end (+x), hanging off the ring by single springs.
  const BodyState ring = test::tapered_body();
  const double x1 = ring.x.maxCoeff();
  check_drag_solve_against_dense(with_cells(ring, {{x1 + 16, 0}, {x1 + 32, 0}, {x1 + 44, 8}}));
  // Two triangles joined at one cell: the outline has two cycles.
  check_drag_solve_against_dense(
      with_cells(BodyState{}, {{0, 0}, {16, 0}, {8, 14}, {32, 0}, {24, -14}}));
}

}  // namespace
}  // namespace animat
