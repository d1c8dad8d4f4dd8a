// The force laws of docs/model.md sections 6-8 in their reference form. The Box2D backend applies
// the drags and the chamber pressure from here (its springs are Box2D joints); the native solver
// computes the same laws over lanes (physics_native/native_forces.h) and is tested against these,
// the spring law included. Each adds (+=) its force on every cell into its own buffer, so each
// source can be tested alone. Forces are in mass * u / step^2; positions in u, velocities in
// u/step.
//
// Evaluation runs in stages over flat arrays: edge geometry (gathered from the cells, shared by
// all sources), then each source computes per-edge forces in a vectorisable loop and scatters
// them to cells in a scalar loop. ForceWorkspace holds the arrays, sized once per scene.
#pragma once

#include <Eigen/Core>
#include <span>
#include <vector>

#include "engine/model/body_scene.h"
#include "engine/model/model_params.h"

namespace animat {

struct ForceBuffer {
  Eigen::ArrayXd fx, fy;

  void resize(int n) {
    fx.setZero(n);
    fy.setZero(n);
  }
  void zero() {
    fx.setZero();
    fy.setZero();
  }
};

// Per-cell symmetric 2x2 blocks G_i = -dF_i/dv_i of the velocity-dependent drags, used by the
// semi-implicit integrator: (I + h/m G_i) dv = h/m F.
struct DragJacobian {
  Eigen::ArrayXd xx, xy, yy;

  void resize(int n) {
    xx.setZero(n);
    xy.setZero(n);
    yy.setZero(n);
  }
  void zero() {
    xx.setZero();
    xy.setZero();
    yy.setZero();
  }
};

// Index arrays derived from a scene and per-edge work arrays. prepare() allocates; the force
// functions never do.
struct ForceWorkspace {
  // Springs: end cells, and geometry of the current state (u, 1/u).
  std::vector<int> a, b;
  Eigen::ArrayXd dx, dy, len, inv_len, ex, ey;  // ex, ey: per-edge force on end a
  // Outline edges (spring indices) and their per-edge forces and Jacobian terms.
  std::vector<int> outline;
  Eigen::ArrayXd ox, oy, oxx, oxy, oyy;
  // Chamber edges, flattened: from cell i to cell j, spring e, chamber c.
  std::vector<int> ci, cj, ce, cc;
  Eigen::ArrayXd inv_rest0;  // 1 / L0 of every spring
  // Per chamber: 1 / number of edges, A0 (u^2), and per step twice the area, the sum of
  // L_rest / L0, and the pressure.
  Eigen::ArrayXd inv_count, area0, twice_area, ratio_sum, pressure;

  void prepare(const BodyScene& scene);
};

// Stage 1: dx, dy, length and 1/length of every spring (1/length = 0 for a zero-length spring).
void update_edge_geometry(const BodyState& s, ForceWorkspace& ws);

// Damped Hooke springs: f = k (L - L_rest) + c (relative velocity along the edge), pulling the
// ends together when stretched. A zero-length spring has no direction and exerts nothing.
void add_spring_forces(std::span<const double> rest, const PhysicsParams& p, const BodyState& s,
                       ForceWorkspace& ws, ForceBuffer& out);

// Quadratic fluid drag on outline edges [paper]: with v the mean velocity of the two ends,
// F_T = -d_T L v_T |v_T| along the edge and F_N = -d_N L v_N |v_N| across it, split equally.
void add_fluid_drag(const PhysicsParams& p, const BodyState& s, ForceWorkspace& ws,
                    ForceBuffer& out, DragJacobian* jacobian = nullptr);

// Developmental drag on every cell: F = -d_dev |v| v.
void add_development_drag(const PhysicsParams& p, const BodyState& s, ForceBuffer& out,
                          DragJacobian* jacobian = nullptr);

// Chamber pressure: p = k_p (A_target - A) / A_target with A_target = A0 s^2, s the mean of
// L_rest / L0 over the chamber's edges; force p L n_out on each edge, split between its ends.
void add_chamber_pressure(std::span<const double> rest, const PhysicsParams& p, const BodyState& s,
                          ForceWorkspace& ws, ForceBuffer& out);

// Signed (counter-clockwise positive) area of chamber c, u^2.
double chamber_area(const BodyScene& scene, int c, const Eigen::ArrayXd& x,
                    const Eigen::ArrayXd& y);

// Actuated rest lengths: L_rest = (1 + A_max (e_a + e_b - c_a - c_b)) L0, with act[i] = e_i - c_i.
void actuated_rest_lengths(std::span<const Edge> springs, std::span<const double> rest0,
                           std::span<const double> act, double actuation_max,
                           std::span<double> rest);
inline void actuated_rest_lengths(const BodyScene& scene, std::span<const double> act,
                                  const PhysicsParams& p, std::span<double> rest) {
  actuated_rest_lengths(scene.springs, scene.rest0, act, p.actuation_max, rest);
}

}  // namespace animat
