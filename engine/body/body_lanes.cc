#include "engine/body/body_lanes.h"

#include <stdexcept>

namespace animat {

void LaneBackend::set_scene(const BodyScene& scene, const BodyState& state) {
  if (scene.development) throw std::logic_error("a lane of a batch takes an adult scene only");
  batch_->set_state(lane_, state);
}

void LaneBackend::step() {
  throw std::logic_error("a lane steps with its batch (BatchedSimulations::step)");
}

void LaneBackend::substep(double) {
  throw std::logic_error("a lane steps with its batch (BatchedSimulations::step)");
}

BatchedSimulations BatchedSimulations::of(const BodySimulation& adult, int lanes) {
  BatchedSimulations b;
  if (adult.developing()) return b;
  b.batch = adult.backend().make_batch(lanes);
  if (!b.batch) return b;
  b.lanes.reserve(lanes);
  for (int i = 0; i < lanes; ++i)
    b.lanes.emplace_back(adult, std::make_unique<LaneBackend>(*b.batch, i));
  b.live.assign(lanes, 1);
  return b;
}

void BatchedSimulations::retire(int i) {
  if (!live[i]) return;
  live[i] = 0;
  batch->retire(i);
}

void BatchedSimulations::step() {
  bool any = false;
  for (std::size_t i = 0; i < lanes.size(); ++i) {
    if (!live[i]) continue;
    if (!lanes[i].begin_step()) {  // stopped by its guard and not yet retired
      retire(static_cast<int>(i));
      continue;
    }
    any = true;
  }
  if (!any) return;
  batch->step();
  for (std::size_t i = 0; i < lanes.size(); ++i)
    if (live[i]) lanes[i].end_step();
}

}  // namespace animat
