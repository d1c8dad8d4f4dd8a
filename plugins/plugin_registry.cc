#include "plugins/plugin_registry.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "base/input_error.h"
#include "plugins/plugin_adapters.h"

namespace animat {

PluginRegistry::PluginRegistry() {
  for (const FirstPartyPart& p : first_party_parts()) {
    PluginInfo info{p.name, p.kind, p.description, {}, {}, ANIMAT_PLUGIN_ABI_VERSION, &p};
    for (const char* const* k = p.keys; k && *k; ++k) info.config_keys.emplace_back(*k);
    plugins_.push_back(std::move(info));
  }
}

const PluginInfo* PluginRegistry::find(animat_plugin_kind kind, std::string_view name) const {
  for (const PluginInfo& p : plugins_)
    if (p.kind == kind && p.name == name) return &p;
  return nullptr;
}

const PluginInfo& PluginRegistry::require(animat_plugin_kind kind, std::string_view name) const {
  if (const PluginInfo* p = find(kind, name)) return *p;
  std::string known;
  for (const PluginInfo& p : plugins_)
    if (p.kind == kind) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(fmt::format("{}: unknown {} '{}' (known: {}; see animat plugins)",
                               plugin_kind_name(kind), plugin_kind_name(kind), name,
                               known.empty() ? "none loaded" : known));
}

namespace {

std::string what(const PluginInfo& p) {
  return fmt::format("{} '{}'", plugin_kind_name(p.kind), p.name);
}

class RegistryParts final : public Parts {
 public:
  RegistryParts(const PluginInfo& backend, const PluginInfo& controller, const PluginInfo& task,
                const Experiment& e)
      : e_(e), backend_(backend), controller_(controller) {
    const auto configured = [&](const PluginInfo& p, auto* configure, auto* release) {
      return std::make_shared<const PluginConfigured>(
          configure, release, std::make_shared<const PluginConfig>(e, p.config_keys), what(p));
    };
    if (!backend.built_in)
      backend_cf_ = configured(backend, backend.backend.configure, backend.backend.release);
    if (!controller.built_in)
      controller_cf_ =
          configured(controller, controller.controller.configure, controller.controller.release);
    if (task.built_in) {
      task_ = task.built_in->task(e_);
      return;
    }
    const std::shared_ptr<const PluginConfigured> cf =
        configured(task, task.task.configure, task.task.release);
    const animat_task_api api = task.task;
    task_.food_tests = std::clamp(api.food_tests, 0, kNumFoodTests);
    task_.fitness = [api, cf](const Evaluation& ev) {
      const animat_test_results r{ev.displacement, kNumFoodTests, ev.remaining.data(),
                                  ev.food_steps.data()};
      const double f = api.fitness(cf->get(), &r);
      // NaN is the fitness callback's failure: it would rank as no number does.
      cf->check(std::isnan(f), "compute a fitness");
      return f;
    };
  }

  std::unique_ptr<PhysicsBackend> backend() const override {
    if (backend_.built_in) return backend_.built_in->backend(e_);
    return make_plugin_backend(backend_.name, backend_.backend, backend_cf_,
                               e_.model.physics.actuation_max);
  }

  std::unique_ptr<CellController> controller(const Genome& genome) const override {
    if (controller_.built_in) return controller_.built_in->controller(e_, genome);
    std::vector<animat_element> elements;
    elements.reserve(genome.elements.size());
    for (const Element& el : genome.elements)
      elements.push_back({type_letter(el.type), el.sign, el.role, el.coords[0], el.coords[1]});
    void* self = controller_.controller.create(controller_cf_->get(), elements.data(),
                                               static_cast<int>(elements.size()),
                                               e_.model.development.max_cells);
    controller_cf_->check(!self, "create one");
    return make_plugin_controller(controller_.controller, controller_cf_, self);
  }

  const TaskRules& task() const override { return task_; }

 private:
  Experiment e_;
  PluginInfo backend_, controller_;
  std::shared_ptr<const PluginConfigured> backend_cf_, controller_cf_;
  TaskRules task_;
};

}  // namespace

std::unique_ptr<const Parts> PluginRegistry::parts(const Experiment& e) const {
  const PluginInfo& backend = require(ANIMAT_PLUGIN_BACKEND, e.backend);
  const PluginInfo& controller = require(ANIMAT_PLUGIN_CONTROLLER, e.scene.controller);
  const PluginInfo& task = require(ANIMAT_PLUGIN_TASK, e.task);
  return std::make_unique<RegistryParts>(backend, controller, task, e);
}

}  // namespace animat
