#include "engine/view/replay.h"

#include "engine/evaluation/evaluator.h"

namespace animat {

Replay record_replay(const Genome& genome, const Experiment& experiment, const Components& c,
                     std::uint64_t eval_seed, int stride) {
  // Every phase is shown, also of a genome that fails a viability check: without the early-out
  // the evaluation runs on and its result is the same (EvaluatorSkips tests).
  Experiment e = experiment;
  e.model.skips.viability_early_out = false;
  const Network net = decode(genome, e.model.grn);
  ReplayRecorder recorder(stride, &net);
  Replay r;
  r.evaluation = evaluate(genome, e, c, eval_seed, &recorder);
  r.experiment = e.name;
  r.provenance = provenance_fields();
  r.backend = e.backend;
  r.controller = e.scene.controller;
  r.cell_radius = e.model.physics.cell_radius;
  r.food_radius = e.model.tests.food_radius;
  r.signal_range = e.model.food.range;
  r.stride = recorder.stride();
  r.channels = recorder.channels();
  r.phases = recorder.phases();
  return r;
}

}  // namespace animat
