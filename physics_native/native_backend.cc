#include "physics_native/native_backend.h"

#include <algorithm>

namespace animat {

void NativeBackend::set_scene(const BodyScene& scene, const BodyState& state) {
  scene_ = scene;
  rest_ = scene.rest0;
  act_.assign(scene.num_cells, 0.0);
  rest_from_act_ = false;
  workspace_.prepare(scene_);
  body_ = std::make_unique<NativeBatch>(scene_, params_, state, 1);
}

std::unique_ptr<BatchPhysics> NativeBackend::make_batch(int lanes) const {
  if (scene_.development || lanes < 1) return nullptr;
  return std::make_unique<NativeBatch>(scene_, params_, state(), lanes);
}

void NativeBackend::set_rest_lengths(std::span<const double> rest) {
  std::copy(rest.begin(), rest.end(), rest_.begin());
  rest_from_act_ = false;
  body_->set_rest_lengths(0, rest_);
}

void NativeBackend::set_actuation(std::span<const double> act) {
  std::copy_n(act.begin(), act_.size(), act_.begin());
  rest_from_act_ = true;
  body_->set_actuation(0, act_);
}

void NativeBackend::evaluate_forces(const BodyState& s, ForceSources& out, DragJacobian* jac) {
  for (ForceBuffer* b : {&out.spring, &out.drag, &out.dev_drag, &out.pressure}) b->zero();
  if (jac) jac->zero();
  if (rest_from_act_) {
    actuated_rest_lengths(scene_, act_, params_, rest_);
    rest_from_act_ = false;
  }
  update_edge_geometry(s, workspace_);
  add_spring_forces(rest_, params_, s, workspace_, out.spring);
  add_fluid_drag(params_, s, workspace_, out.drag, jac);
  if (scene_.development) add_development_drag(params_, s, out.dev_drag, jac);
  if (!scene_.development) add_chamber_pressure(rest_, params_, s, workspace_, out.pressure);
  out.total.fx = out.spring.fx + out.drag.fx + out.dev_drag.fx + out.pressure.fx;
  out.total.fy = out.spring.fy + out.drag.fy + out.dev_drag.fy + out.pressure.fy;
}

}  // namespace animat
