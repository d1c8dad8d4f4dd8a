// Test scaffolding: the forces of one body by the shared force laws, source by source (the
// reference the solver is tested against), and the same forces as the solver's force evaluation
// computes them at one lane.
#pragma once

#include <span>

#include "engine/model/force_laws.h"
#include "physics_native/native_forces.h"

namespace animat::test {

// Each force source in its own buffer, and their sum.
struct ForceSources {
  ForceBuffer spring, drag, dev_drag, pressure, total;

  void resize(int n) {
    for (ForceBuffer* b : {&spring, &drag, &dev_drag, &pressure, &total}) b->resize(n);
  }
};

inline void reference_forces(const BodyScene& scene, std::span<const double> rest,
                             const PhysicsParams& p, const BodyState& s, ForceSources& out,
                             DragJacobian* jac = nullptr) {
  out.resize(s.num_cells());
  for (ForceBuffer* b : {&out.spring, &out.drag, &out.dev_drag, &out.pressure}) b->zero();
  if (jac) jac->zero();
  ForceWorkspace ws;
  ws.prepare(scene);
  update_edge_geometry(s, ws);
  add_spring_forces(rest, p, s, ws, out.spring);
  add_fluid_drag(p, s, ws, out.drag, jac);
  if (scene.development) add_development_drag(p, s, out.dev_drag, jac);
  if (!scene.development) add_chamber_pressure(rest, p, s, ws, out.pressure);
  out.total.fx = out.spring.fx + out.drag.fx + out.dev_drag.fx + out.pressure.fx;
  out.total.fy = out.spring.fy + out.drag.fy + out.dev_drag.fy + out.pressure.fy;
}

// The total force and the per-cell drag blocks as a sub-step of the solver computes them.
inline void solver_forces(const BodyScene& scene, std::span<const double> rest,
                          const PhysicsParams& p, const BodyState& s, ForceBuffer& total,
                          DragJacobian* jac = nullptr) {
  const int n = s.num_cells();
  NativeForces forces;
  forces.prepare(scene, p, 1);
  forces.set_rest_lengths(0, rest);
  WorldState st;
  st.resize(n, 1);
  for (int i = 0; i < n; ++i) {
    st.x[i] = s.x[i];
    st.y[i] = s.y[i];
    st.vx[i] = s.vx[i];
    st.vy[i] = s.vy[i];
  }
  WorldForces f;
  forces.evaluate(st, f);
  total.resize(n);
  if (jac) jac->resize(n);
  for (int i = 0; i < n; ++i) {
    total.fx[i] = f.fx[i];
    total.fy[i] = f.fy[i];
    if (!jac) continue;
    jac->xx[i] = f.gxx[i];
    jac->xy[i] = f.gxy[i];
    jac->yy[i] = f.gyy[i];
  }
}

}  // namespace animat::test
