// What a physics backend is given: the read-only description of a body (topology, rest
// lengths at maturation, chambers) and the mutable state, as structure-of-arrays.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "engine/topology/topology_gabriel.h"

namespace animat {

// Read-only for the duration of a phase (rebuilt every development step, frozen at maturation).
struct BodyScene {
  int num_cells = 0;
  std::vector<Edge> springs;
  std::vector<double> rest0;  // u, L0 of each spring: 2 r in development, the length at maturation
  std::vector<int> outline;   // spring indices with the outer face on a side: fluid drag acts here
  // Chambers (adult only), CSR: chamber c is cells
  // chamber_cells[chamber_start[c]..chamber_start[c+1]) counter-clockwise; chamber_edges holds the
  // spring from each cell to the next.
  std::vector<int> chamber_start{0}, chamber_cells, chamber_edges;
  std::vector<double> chamber_area0;  // u^2, area at maturation
  bool development = false;           // developmental drag on, chambers off

  int num_springs() const { return static_cast<int>(springs.size()); }
  int num_chambers() const { return static_cast<int>(chamber_area0.size()); }
};

// Positions (u) and velocities (u/step) of every cell.
struct BodyState {
  Eigen::ArrayXd x, y, vx, vy;

  void resize(int n) {
    x.resize(n);
    y.resize(n);
    vx.resize(n);
    vy.resize(n);
  }
  int num_cells() const { return static_cast<int>(x.size()); }
};

// One body's state where a world keeps it: cell i at [i * stride] of each array (a lane of a
// world of W lanes has stride W), read without a copy. Valid until the world's next step or
// set_scene; copy() keeps it.
struct StateView {
  using Column = Eigen::Map<const Eigen::ArrayXd, 0, Eigen::InnerStride<>>;
  Column x, y, vx, vy;

  StateView(const double* x, const double* y, const double* vx, const double* vy, int num_cells,
            int stride)
      : x(x, num_cells, Eigen::InnerStride<>(stride)),
        y(y, num_cells, Eigen::InnerStride<>(stride)),
        vx(vx, num_cells, Eigen::InnerStride<>(stride)),
        vy(vy, num_cells, Eigen::InnerStride<>(stride)) {}
  // A whole body is a view of stride 1.
  StateView(const BodyState& s)  // NOLINT(google-explicit-constructor)
      : StateView(s.x.data(), s.y.data(), s.vx.data(), s.vy.data(), s.num_cells(), 1) {}

  int num_cells() const { return static_cast<int>(x.size()); }
  BodyState copy() const {
    BodyState b;
    b.x = x;
    b.y = y;
    b.vx = vx;
    b.vy = vy;
    return b;
  }
};

}  // namespace animat
