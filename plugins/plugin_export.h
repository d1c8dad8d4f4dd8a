// For plugins written in C++ against the engine: the C callback tables of
// plugins/animat_plugin.h around a PhysicsBackend, CellController or TaskRules maker, and the
// entry point (ANIMAT_PLUGIN_EXPORT_ENTRY). Exceptions never cross the ABI: a callback that fails
// reports why where it can (animat_config::report) and returns its documented failure value
// (NULL, NaN, non-zero). The per-step callbacks wrap calls that throw nothing (no allocation
// happens in a step); they are noexcept, so std::terminate, not unwinding through the host's
// C frames, would follow any exception.
#pragma once

#include <algorithm>
#include <exception>
#include <limits>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "base/input_error.h"
#include "plugins/animat_plugin.h"
#include "plugins/first_party.h"
#include "plugins/plugin_config.h"

namespace animat {

namespace plugin_detail {

// Runs `make`; an exception becomes a report to the host (where there is a config to report
// to) and a NULL result.
template <typename Make>
void* reporting(const animat_config* c, Make&& make) noexcept {
  const auto report = [c](const char* key, const char* message) noexcept {
    if (!c || !c->report) return;
    try {
      c->report(c, key, message);
    } catch (...) {  // a host's report must not throw; if it does, NULL still goes back
    }
  };
  try {
    return make();
  } catch (const ConfigKeyError& e) {
    report(e.key.c_str(), e.what());
  } catch (const std::exception& e) {
    report(nullptr, e.what());
  } catch (...) {
    report(nullptr, "an exception that is not a std::exception");
  }
  return nullptr;
}

// The body of animat_plugin_register: an exception becomes a failed registration.
template <typename Register>
int registering(animat_registrar* r, Register&& add) noexcept {
  try {
    return add(r);
  } catch (...) {
    return -1;
  }
}

// What configure makes: the experiment, read from the config once, and the config, valid
// until release, to report to from the calls made with it.
struct Configured {
  Experiment experiment;
  const animat_config* config;
};

inline void release(void* configured) noexcept {
  delete static_cast<Configured*>(configured);
}
inline void* configure(const animat_config* c) noexcept {
  return reporting(c, [&] { return new Configured{experiment_from_config(c), c}; });
}

struct BackendBox {
  std::unique_ptr<PhysicsBackend> backend;
  BodyScene scene;
};

// Runs `call` (returning nothing); an exception becomes a report and the failure value -1.
template <typename Call>
int status(const animat_config* c, Call&& call) noexcept {
  int rc = -1;
  reporting(c, [&]() -> void* {
    call();
    rc = 0;
    return nullptr;
  });
  return rc;
}

inline StateView to_state(const animat_state* s) {
  return {s->x, s->y, s->vx, s->vy, s->num_cells, 1};
}

// The first out->num_cells cells of s into out.
inline void copy_state(const StateView& s, animat_state* out) {
  const int n = std::min(out->num_cells, s.num_cells());
  for (int i = 0; i < n; ++i) {
    out->x[i] = s.x[i];
    out->y[i] = s.y[i];
    out->vx[i] = s.vx[i];
    out->vy[i] = s.vy[i];
  }
}

inline BodyScene to_scene(const animat_scene* c) {
  BodyScene s;
  s.num_cells = c->num_cells;
  const Edge* springs = reinterpret_cast<const Edge*>(c->springs);
  s.springs.assign(springs, springs + c->num_springs);
  s.rest0.assign(c->rest0, c->rest0 + c->num_springs);
  s.outline.assign(c->outline, c->outline + c->num_outline);
  s.chamber_start.assign(c->chamber_start, c->chamber_start + c->num_chambers + 1);
  s.chamber_cells.assign(c->chamber_cells, c->chamber_cells + s.chamber_start.back());
  s.chamber_edges.assign(c->chamber_edges, c->chamber_edges + s.chamber_start.back());
  s.chamber_area0.assign(c->chamber_area0, c->chamber_area0 + c->num_chambers);
  s.development = c->development != 0;
  return s;
}

inline Genome to_genome(const animat_element* genome, int n) {
  Genome g;
  for (int i = 0; i < n; ++i) {
    const auto type = type_from_letter(std::string(1, genome[i].type));
    if (!type)
      throw InputError(fmt::format("genome element {}: unknown type '{}'", i, genome[i].type));
    Element e;
    e.type = *type;
    e.sign = genome[i].sign;
    e.role = genome[i].role;
    e.coords = {genome[i].x, genome[i].y};
    g.elements.push_back(e);
  }
  return g;
}

struct ControllerBox {
  std::unique_ptr<CellController> controller;
  Eigen::MatrixXd inputs;  // kNumInputs x max cells, reused every step
};

inline Evaluation to_evaluation(const animat_test_results* r) {
  Evaluation ev;
  ev.displacement = r->displacement;
  for (int n = 0; n < std::min(r->num_food_tests, kNumFoodTests); ++n) {
    ev.remaining[n] = r->remaining[n];
    ev.food_steps[n] = r->steps[n];
  }
  return ev;
}

}  // namespace plugin_detail

// caps: the ANIMAT_BACKEND_* the table declares (every PhysicsBackend can do both).
template <BackendMaker Make, std::uint32_t caps = ANIMAT_BACKEND_ACTUATION | ANIMAT_BACKEND_LANES>
struct BackendExport {
  using Box = plugin_detail::BackendBox;
  using Cf = plugin_detail::Configured;
  static void* create(const void* configured) noexcept {
    const auto* cf = static_cast<const Cf*>(configured);
    return plugin_detail::reporting(cf->config, [&] {
      auto box = std::make_unique<Box>();
      box->backend = Make(cf->experiment);
      return box.release();
    });
  }
  static void destroy(void* self) noexcept { delete static_cast<Box*>(self); }
  static int set_scene(void* self, const animat_scene* scene, const animat_state* state,
                       int lanes) noexcept {
    auto* b = static_cast<Box*>(self);
    return plugin_detail::status(nullptr, [&] {
      b->scene = plugin_detail::to_scene(scene);
      b->backend->set_scene(b->scene, plugin_detail::to_state(state), lanes);
    });
  }
  static int set_rest_lengths(void* self, int lane, const double* rest, int n) noexcept {
    static_cast<Box*>(self)->backend->set_rest_lengths(lane, std::span<const double>(rest, n));
    return 0;
  }
  static int set_actuation(void* self, int lane, const double* act, int n) noexcept {
    static_cast<Box*>(self)->backend->set_actuation(lane, std::span<const double>(act, n));
    return 0;
  }
  static int retire(void* self, int lane) noexcept {
    static_cast<Box*>(self)->backend->retire(lane);
    return 0;
  }
  static int step(void* self) noexcept {
    static_cast<Box*>(self)->backend->step();
    return 0;
  }
  static int substep(void* self, double h) noexcept {
    static_cast<Box*>(self)->backend->substep(h);
    return 0;
  }
  static int get_state(const void* self, int lane, animat_state* out) noexcept {
    plugin_detail::copy_state(static_cast<const Box*>(self)->backend->state(lane), out);
    return 0;
  }
  static int set_state(void* self, int lane, const animat_state* state) noexcept {
    static_cast<Box*>(self)->backend->set_state(lane, plugin_detail::to_state(state));
    return 0;
  }
  static constexpr animat_backend_api api{.capabilities = caps,
                                          .configure = &plugin_detail::configure,
                                          .release = &plugin_detail::release,
                                          .create = &create,
                                          .destroy = &destroy,
                                          .set_scene = &set_scene,
                                          .set_rest_lengths = &set_rest_lengths,
                                          .set_actuation = &set_actuation,
                                          .retire = &retire,
                                          .step = &step,
                                          .substep = &substep,
                                          .get_state = &get_state,
                                          .set_state = &set_state};
};

template <ControllerMaker Make>
struct ControllerExport {
  using Box = plugin_detail::ControllerBox;
  static void* create(const void* configured, const animat_element* genome, int n,
                      int max_cells) noexcept {
    const auto* cf = static_cast<const plugin_detail::Configured*>(configured);
    return plugin_detail::reporting(cf->config, [&] {
      auto box = std::make_unique<Box>();
      box->controller = Make(cf->experiment, plugin_detail::to_genome(genome, n));
      box->inputs = Eigen::MatrixXd::Zero(kNumInputs, max_cells);
      return box.release();
    });
  }
  static void destroy(void* self) noexcept { delete static_cast<Box*>(self); }
  static void* clone(const void* self) noexcept {
    return plugin_detail::reporting(nullptr, [&] {
      const auto* b = static_cast<const Box*>(self);
      auto box = std::make_unique<Box>();
      box->controller = b->controller->clone();
      box->inputs = b->inputs;
      return box.release();
    });
  }
  static int set_num_cells(void* self, int n) noexcept {
    static_cast<Box*>(self)->controller->set_num_cells(n);
    return 0;
  }
  static int copy_cell(void* self, int from, int to) noexcept {
    static_cast<Box*>(self)->controller->copy_cell(from, to);
    return 0;
  }
  static int set_output(void* self, int output, int cell, double value) noexcept {
    static_cast<Box*>(self)->controller->set_output(static_cast<OutputRole>(output), cell, value);
    return 0;
  }
  static int step(void* self, int step, const double* inputs, const int32_t* springs,
                  int num_springs) noexcept {
    auto* b = static_cast<Box*>(self);
    b->inputs = Eigen::Map<const Eigen::MatrixXd>(inputs, kNumInputs, b->inputs.cols());
    b->controller->step(step, b->inputs,
                        std::span<const Edge>(reinterpret_cast<const Edge*>(springs),
                                              static_cast<std::size_t>(num_springs)));
    return 0;
  }
  static double output(const void* self, int output, int cell) noexcept {
    return static_cast<const Box*>(self)->controller->output(static_cast<OutputRole>(output), cell);
  }
  static int outputs(const void* self, int output, double* out, int n) noexcept {
    static_cast<const Box*>(self)->controller->outputs(
        static_cast<OutputRole>(output), std::span<double>(out, static_cast<std::size_t>(n)));
    return 0;
  }
  static int set_silent_inputs(void* self, std::uint32_t mask) noexcept {
    static_cast<Box*>(self)->controller->set_silent_inputs(mask);
    return 0;
  }
  static constexpr animat_controller_api api{.configure = &plugin_detail::configure,
                                             .release = &plugin_detail::release,
                                             .create = &create,
                                             .destroy = &destroy,
                                             .clone = &clone,
                                             .set_num_cells = &set_num_cells,
                                             .copy_cell = &copy_cell,
                                             .set_output = &set_output,
                                             .step = &step,
                                             .output = &output,
                                             .outputs = &outputs,
                                             .set_silent_inputs = &set_silent_inputs};
};

// A task's rules read once (configure).
template <TaskMaker Make, int FoodTests>
struct TaskExport {
  struct Rules {
    TaskRules rules;
    const animat_config* config;  // valid until release
  };
  static void* configure(const animat_config* c) noexcept {
    return plugin_detail::reporting(c, [&] {
      return new Rules{Make(experiment_from_config(c)), c};
    });
  }
  static void release(void* configured) noexcept { delete static_cast<Rules*>(configured); }
  // A failure is reported and the fitness is NaN, the callback's failure value.
  static double fitness(const void* configured, const animat_test_results* r) noexcept {
    const auto* rules = static_cast<const Rules*>(configured);
    double f = std::numeric_limits<double>::quiet_NaN();
    plugin_detail::reporting(rules->config, [&]() -> void* {
      f = rules->rules.fitness(plugin_detail::to_evaluation(r));
      return nullptr;
    });
    return f;
  }
  static constexpr animat_task_api api{FoodTests, &configure, &release, &fitness};
};

}  // namespace animat

// Defines the library's C entry point around `add` (int add(animat_registrar*), the C++ that
// registers the descriptors): an exception it lets out fails the registration (returns -1)
// instead of crossing into the host.
#define ANIMAT_PLUGIN_EXPORT_ENTRY(add)                        \
  extern "C" int animat_plugin_register(animat_registrar* r) { \
    return ::animat::plugin_detail::registering(r, add);       \
  }
