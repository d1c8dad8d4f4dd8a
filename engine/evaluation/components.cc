#include "engine/evaluation/components.h"

#include <string>

namespace animat {

std::unique_ptr<PhysicsBackend> Components::backend(std::string_view name,
                                                    const Experiment& e) const {
  Experiment named = e;
  named.backend = std::string(name);
  return parts(named)->backend();
}

std::unique_ptr<CellController> Components::controller(std::string_view name, const Experiment& e,
                                                       const Genome& genome) const {
  Experiment named = e;
  named.scene.controller = std::string(name);
  return parts(named)->controller(genome);
}

TaskRules Components::task(std::string_view name, const Experiment& e) const {
  Experiment named = e;
  named.task = std::string(name);
  return parts(named)->task();
}

}  // namespace animat
