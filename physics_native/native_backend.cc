#include "physics_native/native_backend.h"

#include <algorithm>

#include "physics_native/native_batch.h"

namespace animat {

void NativeBackend::set_scene(const BodyScene& scene, const BodyState& state) {
  scene_ = scene;
  rest_ = scene.rest0;
  rest_from_act_ = false;
  state_ = state;
  const int n = scene.num_cells;
  act_.assign(n, 0.0);
  workspace_.prepare(scene_);
  fast_.prepare(scene_, params_, path_);
  forces_.resize(n);
  jacobian_.resize(n);
  stage_.resize(n);
  sum_.resize(n);
  sum_force_.resize(n);
  drag_solver_.prepare(fast_.outline_jacobian(), n);
  dv_x_.setZero(n);
  dv_y_.setZero(n);
}

std::unique_ptr<BatchPhysics> NativeBackend::make_batch(int lanes) const {
  if (scene_.development || lanes < 1) return nullptr;
  return std::make_unique<NativeBatch>(scene_, params_, state_, lanes);
}

void NativeBackend::set_rest_lengths(std::span<const double> rest) {
  std::copy(rest.begin(), rest.end(), rest_.begin());
  rest_from_act_ = false;
  fast_.set_rest_lengths(rest_);
}

void NativeBackend::set_actuation(std::span<const double> act) {
  std::copy_n(act.begin(), act_.size(), act_.begin());
  rest_from_act_ = true;
  fast_.set_actuation(act_);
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

void NativeBackend::step() {
  const int n = scene_.development ? params_.development_substeps : params_.substeps;
  const double h = 1.0 / n;
  for (int k = 0; k < n; ++k) substep(h);
}

void NativeBackend::substep(double h) {
  switch (params_.integrator) {
    case Integrator::kSemiImplicitEuler:
      substep_semi_implicit_euler(h);
      break;
    case Integrator::kVelocityVerlet:
      substep_velocity_verlet(h);
      break;
    case Integrator::kRk4:
      substep_rk4(h);
      break;
  }
}

// v' = v + (I + h/m G)^-1 h/m F(x, v), then x' = x + h v'. G is the drags' Jacobian, so the
// stiff quadratic drag is damped implicitly while the scheme stays consistent with the true force.
void NativeBackend::substep_semi_implicit_euler(double h) {
  const double hm = h / params_.cell_mass;
  if (fast_.fuses_cell_block_step()) {
    fast_.step_cell_blocks(state_, h, hm);
    return;
  }
  if (fast_.fuses_assembly()) {
    fast_.assemble(state_, hm, drag_solver_, dv_x_, dv_y_);
    drag_solver_.solve_assembled(fast_.outline_jacobian(), params_.drag_solve, dv_x_, dv_y_);
  } else {
    evaluate_total(state_, forces_.total, &jacobian_);
    drag_solver_.solve(hm, jacobian_, fast_.outline_jacobian(), forces_.total, params_.drag_solve,
                       dv_x_, dv_y_);
  }
  state_.vx += dv_x_;
  state_.vy += dv_y_;
  state_.x += h * state_.vx;
  state_.y += h * state_.vy;
}

// Velocity Verlet for velocity-dependent forces: the force at the new position is taken at the
// Euler-predicted velocity v + h a, which keeps the method second order.
void NativeBackend::substep_velocity_verlet(double h) {
  const double hm = h / params_.cell_mass;
  evaluate_total(state_, forces_.total);
  state_.vx += 0.5 * hm * forces_.total.fx;
  state_.vy += 0.5 * hm * forces_.total.fy;
  state_.x += h * state_.vx;
  state_.y += h * state_.vy;
  stage_.x = state_.x;
  stage_.y = state_.y;
  stage_.vx = state_.vx + 0.5 * hm * forces_.total.fx;
  stage_.vy = state_.vy + 0.5 * hm * forces_.total.fy;
  evaluate_total(stage_, forces_.total);
  state_.vx += 0.5 * hm * forces_.total.fx;
  state_.vy += 0.5 * hm * forces_.total.fy;
}

void NativeBackend::advance(const BodyState& from, double h, const BodyState& rate,
                            const ForceBuffer& force, BodyState& to) const {
  const double hm = h / params_.cell_mass;
  to.x = from.x + h * rate.vx;
  to.y = from.y + h * rate.vy;
  to.vx = from.vx + hm * force.fx;
  to.vy = from.vy + hm * force.fy;
}

// Classical RK4 on (x, v): sum_ accumulates the weighted stage derivatives.
void NativeBackend::substep_rk4(double h) {
  const double hm = h / params_.cell_mass;
  evaluate_total(state_, forces_.total);  // k1
  sum_.vx = state_.vx;
  sum_.vy = state_.vy;
  sum_force_.fx = forces_.total.fx;
  sum_force_.fy = forces_.total.fy;
  advance(state_, 0.5 * h, state_, forces_.total, stage_);
  for (int k = 2; k <= 4; ++k) {
    evaluate_total(stage_, forces_.total);
    const double w = k == 4 ? 1.0 : 2.0;
    sum_.vx += w * stage_.vx;
    sum_.vy += w * stage_.vy;
    sum_force_.fx += w * forces_.total.fx;
    sum_force_.fy += w * forces_.total.fy;
    if (k < 4) advance(state_, k == 3 ? h : 0.5 * h, stage_, forces_.total, stage_);
  }
  state_.x += (h / 6.0) * sum_.vx;
  state_.y += (h / 6.0) * sum_.vy;
  state_.vx += (hm / 6.0) * sum_force_.fx;
  state_.vy += (hm / 6.0) * sum_force_.fy;
}

}  // namespace animat
