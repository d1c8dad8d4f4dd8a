#include "plugins/first_party.h"

#include <array>
#include <string>

#include <fmt/format.h>

#include "base/input_error.h"

namespace animat {
namespace {

const std::array<std::span<const FirstPartyPart> (*)(), 4> kShares{&native_parts, &box2d_parts,
                                                                   &controller_parts, &task_parts};

const FirstPartyPart& find(animat_plugin_kind kind, std::string_view name) {
  std::string known;
  for (const auto share : kShares)
    for (const FirstPartyPart& p : share()) {
      if (p.descriptor->kind != kind) continue;
      if (p.descriptor->name == name) return p;
      known += (known.empty() ? "" : ", ") + std::string(p.descriptor->name);
    }
  const char* what = kind == ANIMAT_PLUGIN_BACKEND      ? "backend"
                     : kind == ANIMAT_PLUGIN_CONTROLLER ? "controller"
                                                        : "task";
  throw InputError(fmt::format("{}: unknown {} '{}' (known: {})", what, what, name, known));
}

class FirstPartyParts final : public Parts {
 public:
  explicit FirstPartyParts(const Experiment& e)
      : e_(e),
        backend_(find(ANIMAT_PLUGIN_BACKEND, e.backend).backend),
        controller_(find(ANIMAT_PLUGIN_CONTROLLER, e.scene.controller).controller),
        task_(find(ANIMAT_PLUGIN_TASK, e.task).task(e_)) {}
  std::unique_ptr<PhysicsBackend> backend() const override { return backend_(e_); }
  std::unique_ptr<CellController> controller(const Genome& genome) const override {
    return controller_(e_, genome);
  }
  const TaskRules& task() const override { return task_; }

 private:
  Experiment e_;
  BackendMaker backend_;
  ControllerMaker controller_;
  TaskRules task_;
};

class FirstPartyComponents final : public Components {
 public:
  std::unique_ptr<const Parts> parts(const Experiment& e) const override {
    return std::make_unique<FirstPartyParts>(e);
  }
};

}  // namespace

const Components& first_party_components() {
  static const FirstPartyComponents c;
  return c;
}

}  // namespace animat
