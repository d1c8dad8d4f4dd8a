#include "engine/evaluation/in_process_grn.h"

#include "engine/evaluation/experiment_scene.h"

namespace animat {
namespace {

class InProcessGrnParts final : public Parts {
 public:
  InProcessGrnParts(std::unique_ptr<const Parts> plugins, const Experiment& e)
      : plugins_(std::move(plugins)), e_(e) {}
  std::unique_ptr<PhysicsBackend> backend() const override { return plugins_->backend(); }
  std::unique_ptr<CellController> controller(const Genome& genome) const override {
    return make_grn_controller(decode(genome, e_.model.grn, e_.model.skips.prune_grn), e_.model);
  }
  const TaskRules& task() const override { return plugins_->task(); }

 private:
  std::unique_ptr<const Parts> plugins_;
  Experiment e_;
};

}  // namespace

std::unique_ptr<const Parts> InProcessGrn::parts(const Experiment& e) const {
  auto plugins = c_.parts(e);
  if (e.scene.controller != "grn") return plugins;
  return std::make_unique<InProcessGrnParts>(std::move(plugins), e);
}

}  // namespace animat
