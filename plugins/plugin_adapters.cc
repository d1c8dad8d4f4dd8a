#include "plugins/plugin_adapters.h"

#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "base/input_error.h"
#include "engine/model/force_laws.h"

namespace animat {

static_assert(sizeof(Edge) == 2 * sizeof(int32_t), "springs cross the ABI as int32 pairs");

PluginConfigured::PluginConfigured(void* (*configure)(const animat_config*), void (*release)(void*),
                                   std::shared_ptr<const PluginConfig> config, std::string what)
    : config_(std::move(config)), what_(std::move(what)), release_(release) {
  self_ = configure(config_->get());
  try {
    check(!self_, "be configured");
  } catch (...) {
    // A constructor that throws runs no destructor: the instance is released here.
    if (self_) release_(self_);
    throw;
  }
}

PluginConfigured::~PluginConfigured() {
  if (self_) release_(self_);
}

void PluginConfigured::check(bool failed, std::string_view verb) const {
  if (const std::string key = config_->take_undeclared(); !key.empty())
    throw InputError(fmt::format(
        "{}: reads the key '{}', which its config_keys do not declare (declare it)", what_, key));
  if (!failed) return;
  const std::string why = config_->take_report();
  if (why.empty()) throw InputError(fmt::format("{}: could not {}", what_, verb));
  throw InputError(fmt::format("{} (plugin {}: could not {})", why, what_, verb));
}

namespace {

animat_state view(BodyState& s) {
  return {s.num_cells(), s.x.data(), s.y.data(), s.vx.data(), s.vy.data()};
}

// One plugin world, or one per lane for a table without ANIMAT_BACKEND_LANES.
class PluginBackend final : public PhysicsBackend {
 public:
  PluginBackend(std::string name, const animat_backend_api& api,
                std::shared_ptr<const PluginConfigured> cf, double actuation_max)
      : name_(std::move(name)), api_(api), cf_(std::move(cf)), actuation_max_(actuation_max) {}
  ~PluginBackend() override {
    for (void* w : worlds_) api_.destroy(w);
  }

  std::string_view name() const override { return name_; }
  std::unique_ptr<PhysicsBackend> new_world() const override {
    return std::make_unique<PluginBackend>(name_, api_, cf_, actuation_max_);
  }

  void set_scene(const BodyScene& s, const StateView& state, int lanes) override {
    const bool shared = api_.capabilities & ANIMAT_BACKEND_LANES;
    const int worlds = shared ? 1 : lanes;
    while (static_cast<int>(worlds_.size()) < worlds) {
      void* w = api_.create(cf_->get());
      cf_->check(!w, "create a world");
      worlds_.push_back(w);
    }
    while (static_cast<int>(worlds_.size()) > worlds) {
      api_.destroy(worlds_.back());
      worlds_.pop_back();
    }
    animat_scene c{};
    c.num_cells = s.num_cells;
    c.num_springs = s.num_springs();
    c.springs = reinterpret_cast<const int32_t*>(s.springs.data());
    c.rest0 = s.rest0.data();
    c.num_outline = static_cast<int>(s.outline.size());
    c.outline = s.outline.data();
    c.num_chambers = s.num_chambers();
    c.chamber_start = s.chamber_start.data();
    c.chamber_cells = s.chamber_cells.data();
    c.chamber_edges = s.chamber_edges.data();
    c.chamber_area0 = s.chamber_area0.data();
    c.development = s.development ? 1 : 0;
    springs_ = s.springs;
    rest0_ = s.rest0;
    actuated_.resize(rest0_.size());
    states_.assign(lanes, state.copy());
    fresh_.assign(lanes, 1);
    for (int w = 0; w < worlds; ++w) {
      animat_state st = view(states_[w]);
      check(api_.set_scene(worlds_[w], &c, &st, shared ? lanes : 1), "take a scene");
    }
  }
  int lanes() const override { return static_cast<int>(states_.size()); }
  void set_rest_lengths(int lane, std::span<const double> rest) override {
    check(
        api_.set_rest_lengths(world(lane), local(lane), rest.data(), static_cast<int>(rest.size())),
        "set rest lengths");
  }
  // A table without ANIMAT_BACKEND_ACTUATION takes rest lengths computed here.
  void set_actuation(int lane, std::span<const double> act) override {
    if (api_.capabilities & ANIMAT_BACKEND_ACTUATION) {
      check(api_.set_actuation(world(lane), local(lane), act.data(), static_cast<int>(act.size())),
            "set the actuation");
      return;
    }
    actuated_rest_lengths(springs_, rest0_, act, actuation_max_, actuated_);
    set_rest_lengths(lane, actuated_);
  }
  void retire(int lane) override { check(api_.retire(world(lane), local(lane)), "retire a lane"); }
  void step() override {
    for (void* w : worlds_) check(api_.step(w), "step");
    std::fill(fresh_.begin(), fresh_.end(), 0);
  }
  void substep(double h) override {
    for (void* w : worlds_) check(api_.substep(w, h), "take a sub-step");
    std::fill(fresh_.begin(), fresh_.end(), 0);
  }
  StateView state(int lane) const override {
    if (!fresh_[lane]) {
      animat_state st = view(states_[lane]);
      check(api_.get_state(world(lane), local(lane), &st), "give its state");
      fresh_[lane] = 1;
    }
    return states_[lane];
  }
  void set_state(int lane, const StateView& state) override {
    states_[lane] = state.copy();
    animat_state st = view(states_[lane]);
    check(api_.set_state(world(lane), local(lane), &st), "take a state");
    fresh_[lane] = 0;
  }

 private:
  void* world(int lane) const { return worlds_.size() == 1 ? worlds_[0] : worlds_[lane]; }
  int local(int lane) const { return worlds_.size() == 1 ? lane : 0; }
  void check(int rc, std::string_view verb) const { cf_->check(rc != 0, verb); }

  std::string name_;
  animat_backend_api api_;
  std::shared_ptr<const PluginConfigured> cf_;
  double actuation_max_;
  std::vector<void*> worlds_;
  std::vector<Edge> springs_;  // the scene's springs and L0 (u), for set_actuation
  std::vector<double> rest0_, actuated_;
  mutable std::vector<BodyState> states_;
  mutable std::vector<char> fresh_;  // states_[lane] is the world's
};

class PluginController final : public CellController {
 public:
  PluginController(const animat_controller_api& api, std::shared_ptr<const PluginConfigured> cf,
                   void* self)
      : api_(api), cf_(std::move(cf)), self_(self) {}
  ~PluginController() override { api_.destroy(self_); }

  std::unique_ptr<CellController> clone() const override {
    void* copy = api_.clone(self_);
    cf_->check(!copy, "clone a controller");
    return std::make_unique<PluginController>(api_, cf_, copy);
  }
  void set_num_cells(int n) override { check(api_.set_num_cells(self_, n), "set the cells"); }
  void copy_cell(int from, int to) override {
    check(api_.copy_cell(self_, from, to), "copy a cell");
  }
  void set_output(OutputRole role, int cell, double value) override {
    check(api_.set_output(self_, static_cast<int>(role), cell, value), "set an output");
  }
  void step(int step, const Eigen::MatrixXd& inputs, std::span<const Edge> springs) override {
    check(api_.step(self_, step, inputs.data(), reinterpret_cast<const int32_t*>(springs.data()),
                    static_cast<int>(springs.size())),
          "step");
  }
  double output(OutputRole role, int cell) const override {
    const double v = api_.output(self_, static_cast<int>(role), cell);
    cf_->check(std::isnan(v), "give an output");
    return v;
  }
  void outputs(OutputRole role, std::span<double> out) const override {
    check(api_.outputs(self_, static_cast<int>(role), out.data(), static_cast<int>(out.size())),
          "give its outputs");
  }
  void set_silent_inputs(unsigned mask) override {
    check(api_.set_silent_inputs(self_, mask), "take the silent inputs");
  }

 private:
  void check(int rc, std::string_view verb) const { cf_->check(rc != 0, verb); }
  animat_controller_api api_;
  std::shared_ptr<const PluginConfigured> cf_;
  void* self_;
};

}  // namespace

std::unique_ptr<PhysicsBackend> make_plugin_backend(std::string name, const animat_backend_api& api,
                                                    std::shared_ptr<const PluginConfigured> cf,
                                                    double actuation_max) {
  return std::make_unique<PluginBackend>(std::move(name), api, std::move(cf), actuation_max);
}

std::unique_ptr<CellController> make_plugin_controller(const animat_controller_api& api,
                                                       std::shared_ptr<const PluginConfigured> cf,
                                                       void* self) {
  return std::make_unique<PluginController>(api, std::move(cf), self);
}

}  // namespace animat
