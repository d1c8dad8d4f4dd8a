// Where the engine gets its parts by name: physics backends, cell controllers and tasks. The
// plugin registry (plugins/plugin_registry.h) provides them from plugin libraries;
// BuiltinComponents builds the first-party ones directly (tests, benchmarks, and the
// first-party plugins themselves).
#pragma once

#include <functional>
#include <memory>
#include <string_view>

#include "engine/cell_controller.h"
#include "engine/evaluation_result.h"
#include "engine/experiment.h"
#include "engine/physics_backend.h"
#include "genome/genome.h"

namespace animat {

// What a task asks of an evaluation: how many food tests follow test 1, and the fitness.
struct TaskRules {
  int food_tests = kNumFoodTests;
  std::function<double(const Evaluation&)> fitness;
};

class Components {
 public:
  virtual ~Components() = default;
  // Each throws InputError naming the known ones for an unknown name.
  virtual std::unique_ptr<PhysicsBackend> backend(std::string_view name,
                                                  const Experiment& e) const = 0;
  // genome is ignored by controllers that do not read one (a prescribed waveform).
  virtual std::unique_ptr<CellController> controller(std::string_view name, const Experiment& e,
                                                     const Genome& genome) const = 0;
  virtual TaskRules task(std::string_view name, const Experiment& e) const = 0;
};

// f = d / c_m + sum_n (1 - d_n / c_f + s_r (1 - t_n / t_max)) over the food tests run.
double chemotaxis_fitness(const Evaluation& e, const FitnessParams& f, int food_tests);

// Controllers "grn" and "waveform", tasks "chemotaxis" and "locomotion"; backends from `make`.
class BuiltinComponents final : public Components {
 public:
  using BackendMaker =
      std::function<std::unique_ptr<PhysicsBackend>(std::string_view name, const PhysicsParams&)>;
  explicit BuiltinComponents(BackendMaker make) : make_(std::move(make)) {}

  std::unique_ptr<PhysicsBackend> backend(std::string_view name,
                                          const Experiment& e) const override;
  std::unique_ptr<CellController> controller(std::string_view name, const Experiment& e,
                                             const Genome& genome) const override;
  TaskRules task(std::string_view name, const Experiment& e) const override;

 private:
  BackendMaker make_;
};

}  // namespace animat
