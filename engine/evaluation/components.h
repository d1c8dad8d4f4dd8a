// Where the engine gets its parts by name: a physics backend, a cell controller and a task.
// The first-party ones and those of plugin libraries come through the same interface
// (plugins/first_party.h builds them in-process, plugins/plugin_registry.h from plugins).
#pragma once

#include <functional>
#include <memory>
#include <string_view>

#include "engine/config/experiment.h"
#include "engine/evaluation/evaluation_result.h"
#include "engine/model/cell_controller.h"
#include "engine/model/physics_backend.h"
#include "genome/genome.h"

namespace animat {

// What a task asks of an evaluation: how many food tests follow test 1, and the fitness.
struct TaskRules {
  int food_tests = kNumFoodTests;
  std::function<double(const Evaluation&)> fitness;
};

// The parts of one experiment (its backend, scene.controller and task), configured once: every
// evaluation of a run makes its backend and controller here. Thread-safe: any number of
// threads may call these at once.
class Parts {
 public:
  virtual ~Parts() = default;
  virtual std::unique_ptr<PhysicsBackend> backend() const = 0;
  // genome is ignored by controllers that do not read one (a prescribed waveform).
  virtual std::unique_ptr<CellController> controller(const Genome& genome) const = 0;
  virtual const TaskRules& task() const = 0;
};

class Components {
 public:
  virtual ~Components() = default;
  // Configures the experiment's parts. Throws InputError naming the known ones for an unknown
  // name, and the key (with its place in the file) for a setting a part cannot take.
  virtual std::unique_ptr<const Parts> parts(const Experiment& e) const = 0;

  // One part under another name than the experiment's, configured for this call only.
  std::unique_ptr<PhysicsBackend> backend(std::string_view name, const Experiment& e) const;
  std::unique_ptr<CellController> controller(std::string_view name, const Experiment& e,
                                             const Genome& genome) const;
  TaskRules task(std::string_view name, const Experiment& e) const;
};

}  // namespace animat
