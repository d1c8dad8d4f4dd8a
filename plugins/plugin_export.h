// For first-party plugins written in C++: the C callback tables of plugins/animat_plugin.h
// around the engine's own PhysicsBackend, CellController and TaskRules makers, and the entry
// point (ANIMAT_PLUGIN_EXPORT_ENTRY). Exceptions never cross the ABI: a callback that fails
// reports why where it can (animat_config::report) and returns its documented failure value
// (NULL, NaN, non-zero). The callbacks without one are noexcept: what they wrap throws nothing
// but an allocation failure, which the ABI has no way to tell, and std::terminate is then
// better than unwinding through the host's C frames.
#pragma once

#include <algorithm>
#include <exception>
#include <limits>
#include <memory>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "base/input_error.h"
#include "engine/evaluation/components.h"
#include "plugins/animat_plugin.h"
#include "plugins/plugin_config.h"

namespace animat {

using BackendMaker = std::unique_ptr<PhysicsBackend> (*)(const Experiment&);
using ControllerMaker = std::unique_ptr<CellController> (*)(const Experiment&, const Genome&);
using TaskMaker = TaskRules (*)(const Experiment&);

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
  BodyState state;
};

struct BatchBox {
  std::unique_ptr<BatchPhysics> batch;
};

inline BodyState to_state(const animat_state* s) {
  BodyState b;
  b.resize(s->num_cells);
  for (int i = 0; i < s->num_cells; ++i) {
    b.x[i] = s->x[i];
    b.y[i] = s->y[i];
    b.vx[i] = s->vx[i];
    b.vy[i] = s->vy[i];
  }
  return b;
}

// The first out->num_cells cells of s into out.
inline void copy_state(const BodyState& s, animat_state* out) {
  const int n = std::min(out->num_cells, s.num_cells());
  std::copy_n(s.x.data(), n, out->x);
  std::copy_n(s.y.data(), n, out->y);
  std::copy_n(s.vx.data(), n, out->vx);
  std::copy_n(s.vy.data(), n, out->vy);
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

template <BackendMaker Make>
struct BackendExport {
  using Box = plugin_detail::BackendBox;
  static void* made(const Experiment& e) {
    auto box = std::make_unique<Box>();
    box->backend = Make(e);
    return box.release();
  }
  static void* create(const animat_config* c) noexcept {
    return plugin_detail::reporting(c, [&] { return made(experiment_from_config(c)); });
  }
  static void* create_configured(const void* configured) noexcept {
    const auto* cf = static_cast<const plugin_detail::Configured*>(configured);
    return plugin_detail::reporting(cf->config, [&] { return made(cf->experiment); });
  }
  static void destroy(void* self) noexcept { delete static_cast<Box*>(self); }
  static void set_scene(void* self, const animat_scene* scene, const animat_state* state) noexcept {
    auto* b = static_cast<Box*>(self);
    b->scene = plugin_detail::to_scene(scene);
    b->backend->set_scene(b->scene, plugin_detail::to_state(state));
  }
  static void set_rest_lengths(void* self, const double* rest, int n) noexcept {
    static_cast<Box*>(self)->backend->set_rest_lengths(std::span<const double>(rest, n));
  }
  static void step(void* self) noexcept { static_cast<Box*>(self)->backend->step(); }
  static void substep(void* self, double h) noexcept {
    static_cast<Box*>(self)->backend->substep(h);
  }
  static void get_state(const void* self, animat_state* out) noexcept {
    plugin_detail::copy_state(static_cast<const Box*>(self)->backend->state(), out);
  }
  static void set_state(void* self, const animat_state* state) noexcept {
    static_cast<Box*>(self)->backend->set_state(plugin_detail::to_state(state));
  }
  static void set_actuation(void* self, const double* act, int n) noexcept {
    static_cast<Box*>(self)->backend->set_actuation(std::span<const double>(act, n));
  }
  using Batch = plugin_detail::BatchBox;
  static int batches(const void* self) noexcept {
    return static_cast<const Box*>(self)->backend->batches() ? 1 : 0;
  }
  static void* create_batch(const void* self, int lanes) noexcept {
    return plugin_detail::reporting(nullptr, [&]() -> void* {
      auto batch = static_cast<const Box*>(self)->backend->make_batch(lanes);
      return batch ? new Batch{std::move(batch)} : nullptr;
    });
  }
  static void destroy_batch(void* batch) noexcept { delete static_cast<Batch*>(batch); }
  static void batch_set_state(void* batch, int lane, const animat_state* state) noexcept {
    static_cast<Batch*>(batch)->batch->set_state(lane, plugin_detail::to_state(state));
  }
  static void batch_set_rest_lengths(void* batch, int lane, const double* rest, int n) noexcept {
    static_cast<Batch*>(batch)->batch->set_rest_lengths(lane, std::span<const double>(rest, n));
  }
  static void batch_set_actuation(void* batch, int lane, const double* act, int n) noexcept {
    static_cast<Batch*>(batch)->batch->set_actuation(lane, std::span<const double>(act, n));
  }
  static void batch_step(void* batch) noexcept { static_cast<Batch*>(batch)->batch->step(); }
  static void batch_get_state(const void* batch, int lane, animat_state* out) noexcept {
    plugin_detail::copy_state(static_cast<const Batch*>(batch)->batch->state(lane), out);
  }
  static void batch_retire(void* batch, int lane) noexcept {
    static_cast<Batch*>(batch)->batch->retire(lane);
  }
  static constexpr animat_backend_api api{&create,
                                          &destroy,
                                          &set_scene,
                                          &set_rest_lengths,
                                          &step,
                                          &substep,
                                          &get_state,
                                          &set_state,
                                          &set_actuation,
                                          &plugin_detail::configure,
                                          &plugin_detail::release,
                                          &create_configured,
                                          &batches,
                                          &create_batch,
                                          &destroy_batch,
                                          &batch_set_state,
                                          &batch_set_rest_lengths,
                                          &batch_set_actuation,
                                          &batch_step,
                                          &batch_get_state,
                                          &batch_retire};
};

template <ControllerMaker Make>
struct ControllerExport {
  using Box = plugin_detail::ControllerBox;
  static void* made(const Experiment& e, const animat_element* genome, int n, int max_cells) {
    auto box = std::make_unique<Box>();
    box->controller = Make(e, plugin_detail::to_genome(genome, n));
    box->inputs = Eigen::MatrixXd::Zero(kNumInputs, max_cells);
    return box.release();
  }
  static void* create(const animat_config* c, const animat_element* genome, int n,
                      int max_cells) noexcept {
    return plugin_detail::reporting(
        c, [&] { return made(experiment_from_config(c), genome, n, max_cells); });
  }
  static void* create_configured(const void* configured, const animat_element* genome, int n,
                                 int max_cells) noexcept {
    const auto* cf = static_cast<const plugin_detail::Configured*>(configured);
    return plugin_detail::reporting(cf->config,
                                    [&] { return made(cf->experiment, genome, n, max_cells); });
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
  static void set_num_cells(void* self, int n) noexcept {
    static_cast<Box*>(self)->controller->set_num_cells(n);
  }
  static void copy_cell(void* self, int from, int to) noexcept {
    static_cast<Box*>(self)->controller->copy_cell(from, to);
  }
  static void set_output(void* self, int output, int cell, double value) noexcept {
    static_cast<Box*>(self)->controller->set_output(static_cast<OutputRole>(output), cell, value);
  }
  static void step(void* self, int step, const double* inputs, const int32_t* springs,
                   int num_springs) noexcept {
    auto* b = static_cast<Box*>(self);
    b->inputs = Eigen::Map<const Eigen::MatrixXd>(inputs, kNumInputs, b->inputs.cols());
    b->controller->step(step, b->inputs,
                        std::span<const Edge>(reinterpret_cast<const Edge*>(springs),
                                              static_cast<std::size_t>(num_springs)));
  }
  static double output(const void* self, int output, int cell) noexcept {
    return static_cast<const Box*>(self)->controller->output(static_cast<OutputRole>(output), cell);
  }
  static void outputs(const void* self, int output, double* out, int n) noexcept {
    static_cast<const Box*>(self)->controller->outputs(
        static_cast<OutputRole>(output), std::span<double>(out, static_cast<std::size_t>(n)));
  }
  static void set_silent_inputs(void* self, std::uint32_t mask) noexcept {
    static_cast<Box*>(self)->controller->set_silent_inputs(mask);
  }
  static constexpr animat_controller_api api{&create,
                                             &destroy,
                                             &clone,
                                             &set_num_cells,
                                             &copy_cell,
                                             &set_output,
                                             &step,
                                             &output,
                                             &outputs,
                                             &set_silent_inputs,
                                             &plugin_detail::configure,
                                             &plugin_detail::release,
                                             &create_configured};
};

// A task's rules read once (configure), or for one call (fitness without configure).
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
  // A failure is reported and the fitness is NaN, the callbacks' failure value.
  static double fitness_configured(const void* configured, const animat_test_results* r) noexcept {
    const auto* rules = static_cast<const Rules*>(configured);
    double f = std::numeric_limits<double>::quiet_NaN();
    plugin_detail::reporting(rules->config, [&]() -> void* {
      f = rules->rules.fitness(plugin_detail::to_evaluation(r));
      return nullptr;
    });
    return f;
  }
  // A host without configure reads the config at every call.
  static double fitness(const animat_config* c, const animat_test_results* r) noexcept {
    double f = std::numeric_limits<double>::quiet_NaN();
    plugin_detail::reporting(c, [&]() -> void* {
      f = Make(experiment_from_config(c)).fitness(plugin_detail::to_evaluation(r));
      return nullptr;
    });
    return f;
  }
  static constexpr animat_task_api api{FoodTests, &fitness, &configure, &release,
                                       &fitness_configured};
};

}  // namespace animat

// Defines the library's C entry point around `add` (int add(animat_registrar*), the C++ that
// registers the descriptors): an exception it lets out fails the registration (returns -1)
// instead of crossing into the host.
#define ANIMAT_PLUGIN_EXPORT_ENTRY(add)                        \
  extern "C" int animat_plugin_register(animat_registrar* r) { \
    return ::animat::plugin_detail::registering(r, add);       \
  }
