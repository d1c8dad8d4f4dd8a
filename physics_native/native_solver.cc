#include "physics_native/native_solver.h"

#include <algorithm>

#include "base/lane_dispatch.h"

namespace animat {
namespace {

void resize_all(std::size_t n, std::initializer_list<std::vector<double>*> vs) {
  for (std::vector<double>* v : vs) v->resize(n);
}

}  // namespace

void NativeSolver::set_scene(const BodyScene& scene, const StateView& state, int lanes) {
  scene_ = scene;
  n_ = scene.num_cells;
  w_ = lanes;
  slot_.resize(lanes);
  for (int l = 0; l < lanes; ++l) slot_[l] = l;
  retired_.assign(lanes, BodyState{});
  rest_given_.assign(lanes, 0);
  rest_.assign(lanes, scene.rest0);
  std::vector<int> a, b;
  for (int e : scene.outline) {
    a.push_back(scene.springs[e].a);
    b.push_back(scene.springs[e].b);
  }
  solve_.prepare(n_, a, b);
  size_arrays();
  std::fill(act_.begin(), act_.end(), 0.0);
  for (int l = 0; l < lanes; ++l) write_slot(l, state);
  forces_.evaluate(s_, f_);  // sizes f_
}

// The arrays of w_ slots (after the first scene they only shrink as lanes are packed).
void NativeSolver::size_arrays() {
  forces_.prepare(scene_, p_, w_);
  solve_.set_lanes(w_);
  s_.resize(n_, w_);
  stage_.resize(n_, w_);
  const std::size_t nw = std::size_t(n_) * w_;
  act_.resize(nw);
  resize_all(nw, {&dvx_, &dvy_, &sum_x_, &sum_y_, &sum_fx_, &sum_fy_});
}

void NativeSolver::write_slot(int slot, const StateView& b) {
  for (int i = 0; i < n_; ++i) {
    s_.at(s_.x, i, slot) = b.x[i];
    s_.at(s_.y, i, slot) = b.y[i];
    s_.at(s_.vx, i, slot) = b.vx[i];
    s_.at(s_.vy, i, slot) = b.vy[i];
  }
}

StateView NativeSolver::state(int lane) const {
  const int s = slot_[lane];
  if (s < 0) return retired_[lane];
  return {s_.x.data() + s, s_.y.data() + s, s_.vx.data() + s, s_.vy.data() + s, n_, w_};
}

void NativeSolver::set_state(int lane, const StateView& state) {
  if (slot_[lane] >= 0) {
    write_slot(slot_[lane], state);
  } else {
    retired_[lane] = state.copy();
  }
}

void NativeSolver::set_rest_lengths(int lane, std::span<const double> rest) {
  std::copy(rest.begin(), rest.end(), rest_[lane].begin());
  rest_given_[lane] = 1;
}

void NativeSolver::set_actuation(int lane, std::span<const double> act) {
  const int s = slot_[lane];
  if (s < 0) return;
  for (int i = 0; i < n_; ++i) act_[std::size_t(i) * w_ + s] = act[i];
  rest_given_[lane] = 0;
}

void NativeSolver::begin_step(LaneTarget t) {
  forces_.set_actuation(act_, t);
  for (int l = 0; l < lanes(); ++l)
    if (slot_[l] >= 0 && rest_given_[l]) forces_.set_rest_lengths(slot_[l], rest_[l]);
}

void NativeSolver::step() {
  if (w_ == 0) return;
  const LaneTarget t = lane_target();  // once per step, for every loop of it
  begin_step(t);
  const int n = scene_.development ? p_.development_substeps : p_.substeps;
  const double h = 1.0 / n;
  for (int k = 0; k < n; ++k) integrate(h, t);
}

void NativeSolver::substep(double h) {
  if (w_ == 0) return;
  const LaneTarget t = lane_target();
  begin_step(t);
  integrate(h, t);
}

void NativeSolver::integrate(double h, LaneTarget t) {
  switch (p_.integrator) {
    case Integrator::kSemiImplicitEuler:
      return substep_semi_implicit_euler(h, t);
    case Integrator::kVelocityVerlet:
      return substep_velocity_verlet(h, t);
    case Integrator::kRk4:
      return substep_rk4(h, t);
  }
}

// v' = v + (I + h/m G)^-1 h/m F(x, v), then x' = x + h v'. G is the drags' Jacobian, so the
// stiff quadratic drag is damped implicitly while the scheme stays consistent with the true force.
void NativeSolver::substep_semi_implicit_euler(double h, LaneTarget t) {
  run_lanes(t, [&] {
    const double hm = h / p_.cell_mass;
    forces_.evaluate(s_, f_, t);
    solve_.solve(hm, p_.drag_solve.mode == DragImplicit::kCoupled, f_, dvx_, dvy_, t);
    const std::size_t nw = std::size_t(n_) * w_;
#pragma omp simd
    for (std::size_t i = 0; i < nw; ++i) {
      s_.vx[i] += dvx_[i];
      s_.vy[i] += dvy_[i];
      s_.x[i] += h * s_.vx[i];
      s_.y[i] += h * s_.vy[i];
    }
  });
}

// Velocity Verlet for velocity-dependent forces: the force at the new position is taken at the
// Euler-predicted velocity v + h a, which keeps the method second order.
void NativeSolver::substep_velocity_verlet(double h, LaneTarget t) {
  run_lanes(t, [&] {
    const double hm = h / p_.cell_mass;
    const std::size_t nw = std::size_t(n_) * w_;
    forces_.evaluate(s_, f_, t);
#pragma omp simd
    for (std::size_t i = 0; i < nw; ++i) {
      s_.vx[i] += 0.5 * hm * f_.fx[i];
      s_.vy[i] += 0.5 * hm * f_.fy[i];
      s_.x[i] += h * s_.vx[i];
      s_.y[i] += h * s_.vy[i];
      stage_.x[i] = s_.x[i];
      stage_.y[i] = s_.y[i];
      stage_.vx[i] = s_.vx[i] + 0.5 * hm * f_.fx[i];
      stage_.vy[i] = s_.vy[i] + 0.5 * hm * f_.fy[i];
    }
    forces_.evaluate(stage_, f_, t);
#pragma omp simd
    for (std::size_t i = 0; i < nw; ++i) {
      s_.vx[i] += 0.5 * hm * f_.fx[i];
      s_.vy[i] += 0.5 * hm * f_.fy[i];
    }
  });
}

// Classical RK4 on (x, v), the weighted stage derivatives summed in order.
void NativeSolver::substep_rk4(double h, LaneTarget t) {
  run_lanes(t, [&] {
    const double hm = h / p_.cell_mass;
    const std::size_t nw = std::size_t(n_) * w_;
    forces_.evaluate(s_, f_, t);  // k1
#pragma omp simd
    for (std::size_t i = 0; i < nw; ++i) {
      sum_x_[i] = s_.vx[i];
      sum_y_[i] = s_.vy[i];
      sum_fx_[i] = f_.fx[i];
      sum_fy_[i] = f_.fy[i];
      stage_.x[i] = s_.x[i] + 0.5 * h * s_.vx[i];
      stage_.y[i] = s_.y[i] + 0.5 * h * s_.vy[i];
      stage_.vx[i] = s_.vx[i] + 0.5 * hm * f_.fx[i];
      stage_.vy[i] = s_.vy[i] + 0.5 * hm * f_.fy[i];
    }
    for (int k = 2; k <= 4; ++k) {
      forces_.evaluate(stage_, f_, t);
      const double w = k == 4 ? 1.0 : 2.0, a = k == 3 ? h : 0.5 * h, am = a / p_.cell_mass;
#pragma omp simd
      for (std::size_t i = 0; i < nw; ++i) {
        sum_x_[i] += w * stage_.vx[i];
        sum_y_[i] += w * stage_.vy[i];
        sum_fx_[i] += w * f_.fx[i];
        sum_fy_[i] += w * f_.fy[i];
        if (k == 4) continue;
        const double vx = stage_.vx[i], vy = stage_.vy[i];
        stage_.x[i] = s_.x[i] + a * vx;
        stage_.y[i] = s_.y[i] + a * vy;
        stage_.vx[i] = s_.vx[i] + am * f_.fx[i];
        stage_.vy[i] = s_.vy[i] + am * f_.fy[i];
      }
    }
#pragma omp simd
    for (std::size_t i = 0; i < nw; ++i) {
      s_.x[i] += (h / 6.0) * sum_x_[i];
      s_.y[i] += (h / 6.0) * sum_y_[i];
      s_.vx[i] += (hm / 6.0) * sum_fx_[i];
      s_.vy[i] += (hm / 6.0) * sum_fy_[i];
    }
  });
}

void NativeSolver::retire(int lane) {
  if (slot_[lane] < 0) return;
  retired_[lane] = state(lane).copy();
  slot_[lane] = -1;
  const int live =
      static_cast<int>(std::count_if(slot_.begin(), slot_.end(), [](int s) { return s >= 0; }));
  if (live <= w_ / 2) pack();
}

// The live lanes into the first slots of a narrower world (the buffers only shrink). Their
// actuation is set again before the next step, as every step begins.
void NativeSolver::pack() {
  std::vector<BodyState> live;
  for (int l = 0; l < lanes(); ++l)
    if (slot_[l] >= 0) live.push_back(state(l).copy());
  int next = 0;
  for (int& s : slot_)
    if (s >= 0) s = next++;
  w_ = next;
  if (w_ == 0) return;
  size_arrays();
  for (int l = 0, k = 0; l < lanes(); ++l)
    if (slot_[l] >= 0) write_slot(slot_[l], live[k++]);
}

}  // namespace animat
