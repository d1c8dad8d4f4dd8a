#include "physics_box2d/box2d_backend.h"

#include <box2d/box2d.h>

#include <algorithm>
#include <vector>

#include "engine/model/force_laws.h"

namespace animat {
namespace {

// One body in a b2World of its own.
// Model time: one simulation step is one Box2D second, so velocities scale like lengths and
// forces like accelerations (mass is the same): F_box2d = meters_per_unit * F_model, while a
// spring's stiffness (force per length) and damping (force per velocity) carry over unchanged.
class Box2dBody {
 public:
  Box2dBody(const PhysicsParams& p, bool point_masses)
      : params_(p), box2d_(p.box2d), point_masses_(point_masses), scale_(p.box2d.meters_per_unit) {}

  // Cells are only ever appended (divisions), so existing bodies and the joints of springs
  // that persist are kept; fewer cells than before means a new body, and a new world.
  void set_scene(const BodyScene& scene, const StateView& state) {
    if (world_ && scene.num_cells < scene_.num_cells) clear_world();
    const std::vector<Edge> old_springs = world_ ? scene_.springs : std::vector<Edge>{};
    const std::vector<double> old_rest = world_ ? rest_ : std::vector<double>{};
    scene_ = scene;
    rest_ = scene.rest0;
    actuated_.resize(rest_.size());
    state_ = state.copy();
    workspace_.prepare(scene_);
    for (ForceBuffer* f : {&drag_, &dev_drag_, &pressure_}) f->resize(scene.num_cells);
    if (!world_) build_world();
    while (static_cast<int>(bodies_.size()) < scene.num_cells) add_body();
    update_joints(old_springs, old_rest);
    write_state(state);
    read_state();  // the state as Box2D holds it (float)
  }

  void set_rest_lengths(std::span<const double> rest) {
    for (std::size_t e = 0; e < joints_.size(); ++e) {
      if (rest[e] == rest_[e]) continue;  // SetLength only when the length changed
      rest_[e] = rest[e];
      joints_[e]->SetLength(static_cast<float>(scale_ * rest[e]));
    }
  }

  void set_actuation(std::span<const double> act) {
    actuated_rest_lengths(scene_, act, params_, actuated_);
    set_rest_lengths(actuated_);
  }

  // Forces from the shared laws at the current state, then one Box2D Step of h.
  void substep(double h) {
    for (ForceBuffer* f : {&drag_, &dev_drag_, &pressure_}) f->zero();
    update_edge_geometry(state_, workspace_);
    add_fluid_drag(params_, state_, workspace_, drag_);
    if (scene_.development) {
      add_development_drag(params_, state_, dev_drag_);
    } else {
      add_chamber_pressure(rest_, params_, state_, workspace_, pressure_);
    }
    for (int i = 0; i < scene_.num_cells; ++i) {
      const double fx = drag_.fx[i] + dev_drag_.fx[i] + pressure_.fx[i];
      const double fy = drag_.fy[i] + dev_drag_.fy[i] + pressure_.fy[i];
      bodies_[i]->ApplyForceToCenter(
          b2Vec2(static_cast<float>(scale_ * fx), static_cast<float>(scale_ * fy)), false);
    }
    world_->Step(static_cast<float>(h), box2d_.velocity_iterations, box2d_.position_iterations);
    read_state();
  }

  const BodyState& state() const { return state_; }

  // Restores by rebuilding the world, so no warm-starting impulse of the old run survives and a
  // replay from a snapshot is exact.
  void set_state(const StateView& state) {
    const std::vector<double> rest = rest_;
    const BodyState copy = state.copy();  // the view may be of this body
    clear_world();
    const BodyScene scene = scene_;
    set_scene(scene, copy);
    set_rest_lengths(rest);
  }

 private:
  void clear_world() {
    world_.reset();
    bodies_.clear();
    joints_.clear();
  }

  void build_world() {
    world_ = std::make_unique<b2World>(b2Vec2(0.0f, 0.0f));
    world_->SetAllowSleeping(false);
    world_->SetContinuousPhysics(false);
  }

  void add_body() {
    b2BodyDef def;
    def.type = b2_dynamicBody;
    def.fixedRotation = true;  // point masses
    b2Body* body = world_->CreateBody(&def);
    if (!point_masses_) {
      b2CircleShape circle;
      circle.m_radius = static_cast<float>(scale_ * params_.cell_radius);
      b2FixtureDef fixture;
      fixture.shape = &circle;
      fixture.density = 0.0f;       // the mass is set below, as without a fixture
      fixture.filter.maskBits = 0;  // collides with nothing: cells are not rigid discs
      body->CreateFixture(&fixture);
    }
    b2MassData mass;
    mass.mass = static_cast<float>(params_.cell_mass);
    mass.center.SetZero();
    mass.I = 0.0f;
    body->SetMassData(&mass);
    bodies_.push_back(body);
  }

  b2DistanceJoint* make_joint(const Edge& e, double rest) {
    b2DistanceJointDef def;
    def.bodyA = bodies_[e.a];
    def.bodyB = bodies_[e.b];
    def.length = static_cast<float>(scale_ * rest);
    def.minLength = 0.0f;  // open limits: a spring, not a rod (Initialize() would make it rigid)
    def.maxLength = FLT_MAX;
    def.stiffness = static_cast<float>(params_.spring_k);
    def.damping = static_cast<float>(params_.spring_c);
    def.collideConnected = true;
    return static_cast<b2DistanceJoint*>(world_->CreateJoint(&def));
  }

  // Keeps the joints of springs that persist, destroys the others, creates the new ones
  // (both lists are sorted by (a, b), as the Gabriel graph returns them).
  // A kept joint keeps its warm-start impulse: SetLength (which zeroes it) only on a change.
  void update_joints(const std::vector<Edge>& old_springs, const std::vector<double>& old_rest) {
    std::vector<b2DistanceJoint*> next(scene_.springs.size(), nullptr);
    std::size_t o = 0;
    for (std::size_t e = 0; e < scene_.springs.size(); ++e) {
      const Edge& s = scene_.springs[e];
      auto before = [](const Edge& x, const Edge& y) {
        return x.a < y.a || (x.a == y.a && x.b < y.b);
      };
      while (o < old_springs.size() && before(old_springs[o], s))
        world_->DestroyJoint(joints_[o++]);
      if (o < old_springs.size() && old_springs[o] == s) {
        next[e] = joints_[o];
        if (old_rest[o] != scene_.rest0[e])
          next[e]->SetLength(static_cast<float>(scale_ * scene_.rest0[e]));
        ++o;
      } else {
        next[e] = make_joint(s, scene_.rest0[e]);
      }
    }
    while (o < old_springs.size()) world_->DestroyJoint(joints_[o++]);
    joints_ = std::move(next);
  }

  void write_state(const StateView& s) {
    for (int i = 0; i < scene_.num_cells; ++i) {
      bodies_[i]->SetTransform(
          b2Vec2(static_cast<float>(scale_ * s.x[i]), static_cast<float>(scale_ * s.y[i])), 0.0f);
      bodies_[i]->SetLinearVelocity(
          b2Vec2(static_cast<float>(scale_ * s.vx[i]), static_cast<float>(scale_ * s.vy[i])));
    }
  }

  void read_state() {
    const double inv = 1.0 / scale_;
    for (int i = 0; i < scene_.num_cells; ++i) {
      const b2Vec2& p = bodies_[i]->GetPosition();
      const b2Vec2& v = bodies_[i]->GetLinearVelocity();
      state_.x[i] = inv * p.x;
      state_.y[i] = inv * p.y;
      state_.vx[i] = inv * v.x;
      state_.vy[i] = inv * v.y;
    }
  }

  PhysicsParams params_;
  Box2dParams box2d_;
  bool point_masses_;  // skips.box2d_point_masses
  double scale_;
  BodyScene scene_;
  std::vector<double> rest_;
  std::vector<double> actuated_;  // u, work space of set_actuation
  BodyState state_;
  ForceWorkspace workspace_;
  ForceBuffer drag_, dev_drag_, pressure_;
  std::unique_ptr<b2World> world_;
  std::vector<b2Body*> bodies_;
  std::vector<b2DistanceJoint*> joints_;
};

// A world of lanes: each lane a body in its own b2World, stepped one after another.
class Box2dBackend final : public PhysicsBackend {
 public:
  Box2dBackend(const PhysicsParams& p, bool point_masses)
      : params_(p), point_masses_(point_masses) {}

  std::string_view name() const override { return "box2d"; }
  std::unique_ptr<PhysicsBackend> new_world() const override {
    return std::make_unique<Box2dBackend>(params_, point_masses_);
  }
  // A lane keeps its b2World where it had one (a development step keeps its joints' warm
  // starts).
  void set_scene(const BodyScene& scene, const StateView& state, int lanes) override {
    const BodyState start = state.copy();  // the view may be of lane 0
    if (static_cast<int>(bodies_.size()) > lanes)
      bodies_.erase(bodies_.begin() + lanes, bodies_.end());
    while (static_cast<int>(bodies_.size()) < lanes) bodies_.emplace_back(params_, point_masses_);
    live_.assign(lanes, 1);
    for (Box2dBody& b : bodies_) b.set_scene(scene, start);
  }
  int lanes() const override { return static_cast<int>(bodies_.size()); }
  void set_rest_lengths(int lane, std::span<const double> rest) override {
    bodies_[lane].set_rest_lengths(rest);
  }
  void set_actuation(int lane, std::span<const double> act) override {
    bodies_[lane].set_actuation(act);
  }
  void retire(int lane) override { live_[lane] = 0; }
  void step() override {
    const int n = params_.box2d.substeps;
    for (std::size_t l = 0; l < bodies_.size(); ++l)
      if (live_[l])
        for (int k = 0; k < n; ++k) bodies_[l].substep(1.0 / n);
  }
  void substep(double h) override {
    for (std::size_t l = 0; l < bodies_.size(); ++l)
      if (live_[l]) bodies_[l].substep(h);
  }
  StateView state(int lane) const override { return bodies_[lane].state(); }
  void set_state(int lane, const StateView& state) override { bodies_[lane].set_state(state); }

 private:
  PhysicsParams params_;
  bool point_masses_;
  std::vector<Box2dBody> bodies_;
  std::vector<char> live_;
};

}  // namespace

std::unique_ptr<PhysicsBackend> make_box2d_backend(const PhysicsParams& physics,
                                                   bool point_masses) {
  return std::make_unique<Box2dBackend>(physics, point_masses);
}

}  // namespace animat
