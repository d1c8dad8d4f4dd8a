// The native solver's force evaluation, for one body (W = 1) or many at once: W lanes of one
// topology (the four food tests of an individual start from one snapshot, so their springs,
// outline and chambers are the same), every per-cell and per-spring quantity stored with the
// lane innermost ([item * W + lane]).
// Each loop over springs, outline edges or chambers runs over the lanes inside, with the same
// operations in the same order for every lane and no sum across lanes: a lane's result does not
// depend on W or on what the other lanes hold, to the bit, and the compiler vectorises the lane
// loop at whatever width the target has (docs/batching.md).
//
// The forces are the shared force laws' (engine/model/force_laws.h), source by source: springs,
// fluid drag with its Jacobian blocks, developmental drag (development) or chamber pressure
// (adult), each into its own accumulator, summed in the force laws' order. A lane equals the
// force laws on that lane's state to round-off (the springs are taken in
// another order).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "base/lane_dispatch.h"
#include "engine/model/body_scene.h"
#include "engine/model/model_params.h"

namespace animat {

// The lane counts the solver's kernels are compiled for, each with its loops unrolled to a fixed
// count (f.template operator()<W>()); any other count runs the loops of a variable count (W = 0).
template <class F>
void with_lane_count(int w, const F& f) {
  switch (w) {
    case 1:
      return f.template operator()<1>();
    case 4:
      return f.template operator()<4>();
    case 8:
      return f.template operator()<8>();
    case 16:
      return f.template operator()<16>();
    default:
      return f.template operator()<0>();
  }
}

// Views of W lanes, which the kernels take: pointers to where one item's lanes start in each
// array ([item * W]), T = double or const double. Two views a kernel writes never overlap (a
// spring's or block's two ends are different items), which the `omp simd` on every lane loop
// asserts, so the loops vectorise without alias checks (docs/benchmarks.md).
template <class T>
struct Vec2Lanes {  // a 2-vector per item
  T *x, *y;
  Vec2Lanes at(std::size_t o) const { return {x + o, y + o}; }
  operator Vec2Lanes<const T>() const { return {x, y}; }
};
template <class T>
struct Sym2Lanes {  // a symmetric 2x2 block per item
  T *xx, *xy, *yy;
  Sym2Lanes at(std::size_t o) const { return {xx + o, xy + o, yy + o}; }
  operator Sym2Lanes<const T>() const { return {xx, xy, yy}; }
};
template <class T>
struct Mat2Lanes {  // a general 2x2 block per item, row-major
  T *a00, *a01, *a10, *a11;
  Mat2Lanes at(std::size_t o) const { return {a00 + o, a01 + o, a10 + o, a11 + o}; }
  Mat2Lanes transposed() const { return {a00, a10, a01, a11}; }
  operator Mat2Lanes<const T>() const { return {a00, a01, a10, a11}; }
};

// The state of W lanes of bodies of n cells: positions (u) and velocities (u/step).
struct WorldState {
  int num_cells = 0, lanes = 0;
  std::vector<double> x, y, vx, vy;  // [cell * lanes + lane]

  void resize(int cells, int width);
  double& at(std::vector<double>& v, int cell, int lane) { return v[cell * lanes + lane]; }
  double at(const std::vector<double>& v, int cell, int lane) const {
    return v[cell * lanes + lane];
  }
};

// Per cell and lane: the total force (mass u / step^2) and the fluid drag's Jacobian block
// -dF_i/dv_i (mass / step); per outline edge and lane the edge's block G_e, which is also the
// coupling -dF_a/dv_b of its two ends.
struct WorldForces {
  std::vector<double> fx, fy, gxx, gxy, gyy;  // [cell * lanes + lane]
  std::vector<double> oxx, oxy, oyy;          // [outline edge * lanes + lane]
};

class NativeForces {
 public:
  // A scene (development: developmental drag, no pressure; adult: chamber pressure) for `lanes`
  // lanes; allocates. evaluate() sizes `out` at its first call and never allocates after it.
  void prepare(const BodyScene& scene, const PhysicsParams& p, int lanes);
  // Each lane's actuation e - c per cell ([cell * lanes + lane]): its rest lengths
  // L_rest = (1 + A_max (act_a + act_b)) L0 and chamber targets A0 s^2.
  void set_actuation(std::span<const double> act, LaneTarget target = lane_target());
  // One lane's rest lengths (u) instead, until the next set_actuation.
  void set_rest_lengths(int lane, std::span<const double> rest);
  // Forces of every lane at state s.
  void evaluate(const WorldState& s, WorldForces& out, LaneTarget target = lane_target());
  int lanes() const { return w_; }
  // Outline edges as spring indices, and each spring's end cells.
  const std::vector<int>& outline() const { return outline_; }
  int end_a(int spring) const { return a_[spring]; }
  int end_b(int spring) const { return b_[spring]; }

 private:
  template <int W>
  void evaluate_lanes(const WorldState& s, WorldForces& out);
  template <int W>
  void evaluate_pressure(const WorldState& s);

  PhysicsParams p_;
  bool development_ = false;
  int w_ = 0, nc_ = 0, ns_ = 0, nch_ = 0;
  std::vector<int> a_, b_, outline_;
  std::vector<double> rest0_, inv_rest0_;
  // Chamber edges flattened (from cell ci to cj along spring ce, in chamber cc), and per
  // chamber 1 / number of edges and A0 (u^2).
  std::vector<int> ci_, cj_, ce_, cc_;
  std::vector<double> inv_count_, area0_;
  // The order each loop takes its items in (spread_order: no addition waits for the last).
  std::vector<int> spring_order_, outline_order_, area_order_, push_order_;
  // Per spring and lane: rest length (u) and geometry.
  std::vector<double> rest_, dx_, dy_, len_, inv_len_;
  // Per chamber and lane: twice the area, the sum of L_rest / L0, pressure / 2.
  std::vector<double> twice_, ratio_sum_, pressure_;
  // Per cell and lane: each source's force.
  std::vector<double> sfx_, sfy_, dfx_, dfy_, vfx_, vfy_, pfx_, pfy_;
};

}  // namespace animat
