// Builders shared by the engine and physics tests: bodies, scenes, waveform-driven simulations.
#pragma once

#include <memory>
#include <vector>

#include "base/rng.h"
#include "engine/body/body_shapes.h"
#include "engine/body/body_simulation.h"
#include "engine/body/body_topology.h"
#include "engine/body/controller_waveform_cells.h"
#include "physics_native/native_solver.h"

namespace animat::test {

// Five cells wide at -x tapering to one at +x: blunt at -x, pointed at +x (20 cells).
inline BodyState tapered_body() {
  const int rows[] = {5, 5, 4, 3, 2, 1};
  return rows_body(rows, 16.0);
}

// The body with every cell moved by up to `shift` u and given a random velocity of up to
// `speed` u/step in each direction.
inline BodyState perturbed(BodyState s, Rng& rng, double shift = 3.0, double speed = 1.0) {
  for (int i = 0; i < s.num_cells(); ++i) {
    s.x[i] += rng.uniform(-shift, shift);
    s.y[i] += rng.uniform(-shift, shift);
    s.vx[i] = rng.uniform(-speed, speed);
    s.vy[i] = rng.uniform(-speed, speed);
  }
  return s;
}

// n cells at random in a 60 x 40 u box, with random velocities of up to `speed` u/step in each
// direction (none drawn when speed is 0).
inline BodyState random_cells(Rng& rng, int n, double speed = 0.0) {
  BodyState body;
  body.resize(n);
  for (int i = 0; i < n; ++i) {
    body.x[i] = rng.uniform(0, 60);
    body.y[i] = rng.uniform(0, 40);
    if (speed == 0.0) continue;
    body.vx[i] = rng.uniform(-speed, speed);
    body.vy[i] = rng.uniform(-speed, speed);
  }
  return body;
}

inline double centre_x(const StateView& s) {
  return s.x.mean();
}
inline double centre_y(const StateView& s) {
  return s.y.mean();
}
inline double length_x(const StateView& s) {
  return s.x.maxCoeff() - s.x.minCoeff();
}

inline BodySimulation waveform_sim(const ModelParams& p, const WaveformParams& w,
                                   const BodyState& body) {
  BodySimulation sim(p, std::make_unique<NativeSolver>(p.physics),
                     std::make_unique<WaveformController>(w, p.development.max_cells));
  sim.start_adult(body);
  return sim;
}

// Three cells wide at -x tapering to one at +x (14 cells): the swimming scene (README.md,
// "Calibration of the pulsation scene").
inline BodyState slender_body() {
  const int rows[] = {3, 3, 3, 2, 2, 1};
  return rows_body(rows, 16.0);
}

// Uniform pulsation of e - c between -amplitude and +amplitude; rise_fraction 0.15 is fast
// expansion / slow contraction, 0.85 the reverse.
inline WaveformParams pulsation(double rise_fraction, double period = 60.0,
                                double amplitude = 0.5) {
  WaveformParams w;
  w.period = period;
  w.rise_fraction = rise_fraction;
  w.amplitude = amplitude;
  return w;
}

inline ModelParams no_drag(ModelParams p = {}) {
  p.physics.drag_normal = 0.0;
  p.physics.drag_tangential = 0.0;
  return p;
}

}  // namespace animat::test
