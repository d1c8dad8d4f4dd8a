#include "engine/view/replay_recorder.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/body/controller_grn.h"

namespace animat {
namespace {

const GrnBatch<float>* grn_of(const CellController& c) {
  const auto* g = dynamic_cast<const GrnController<float>*>(&c);
  return g ? &g->grn() : nullptr;
}

ReplayChannels channels_of(const CellController& c, const Network* net) {
  ReplayChannels ch;
  const GrnBatch<float>* grn = grn_of(c);
  if (grn) {
    for (int k = 0; k < kNumInputs; ++k) {
      ch.names.push_back(fmt::format("input {}", input_role_name(k)));
      ch.max.push_back(1.0);  // morphogens, bias and food signal lie in [0, 1]
    }
    const bool named = net && net->num_kept() == grn->num_kept();
    for (int r = 0; r < grn->num_kept(); ++r) {
      const bool diffusive = std::ranges::count(grn->diffusive_rows(), r) > 0;
      ch.names.push_back(
          fmt::format("product {}{}", named ? net->kept[r] : r, diffusive ? " (diffusive)" : ""));
      ch.max.push_back(named ? net->c_max[r] : 1.0);
    }
  }
  for (int o = 0; o < kNumOutputs; ++o) {
    ch.names.push_back(fmt::format("output {}", output_role_name(o)));
    const bool named = grn && net && net->num_kept() == grn->num_kept();
    ch.max.push_back(named ? net->c_max[net->num_kept() + o] : 1.0);
  }
  return ch;
}

}  // namespace

ReplayTopology topology_of(const BodyScene& scene) {
  ReplayTopology t;
  for (const Edge& e : scene.springs) {
    t.springs.push_back(e.a);
    t.springs.push_back(e.b);
  }
  t.outline = scene.outline;
  for (int c = 0; c < scene.num_chambers(); ++c)
    t.chambers.emplace_back(scene.chamber_cells.begin() + scene.chamber_start[c],
                            scene.chamber_cells.begin() + scene.chamber_start[c + 1]);
  return t;
}

ReplayRecorder::ReplayRecorder(int stride, const Network* net)
    : stride_(std::max(1, stride)), net_(net) {}

void ReplayRecorder::begin_phase(std::string_view name, const BodySimulation& sim,
                                 const FoodParticle* food) {
  if (channels_.names.empty()) channels_ = channels_of(sim.controller(), net_);
  ReplayPhase& p = phases_.emplace_back();
  p.name = name;
  if (food) p.food = *food;
  phase_start_ = sim.steps_done();
  record(sim);
}

void ReplayRecorder::after_step(const BodySimulation& sim) {
  if ((sim.steps_done() - phase_start_) % stride_ == 0) record(sim);
}

void ReplayRecorder::end_phase(const BodySimulation& sim, std::string_view summary) {
  ReplayPhase& p = phases_.back();
  p.summary = summary;
  // The last state, after the final step and any maturation: it replaces a frame of the same
  // step, which may still show the developing layout.
  if (p.step.back() == sim.steps_done() - phase_start_) drop_last_frame(p);
  record(sim);
}

void ReplayRecorder::drop_last_frame(ReplayPhase& p) const {
  const int first = p.first.back();
  p.step.pop_back();
  p.cells.pop_back();
  p.topology.pop_back();
  p.first.pop_back();
  p.x.resize(first);
  p.y.resize(first);
  p.activation.resize(first);
  p.state.resize(static_cast<std::size_t>(first) * channels_.names.size());
}

void ReplayRecorder::record(const BodySimulation& sim) {
  ReplayPhase& p = phases_.back();
  ReplayTopology t = topology_of(sim.scene());
  auto same = std::ranges::find(p.topologies, t);
  if (same == p.topologies.end()) {
    p.topologies.push_back(std::move(t));
    same = p.topologies.end() - 1;
  }
  p.topology.push_back(static_cast<int>(same - p.topologies.begin()));
  const int n = sim.num_cells();
  p.step.push_back(sim.steps_done() - phase_start_);
  p.cells.push_back(n);
  p.first.push_back(static_cast<int>(p.x.size()));
  const StateView s = sim.state();
  const CellController& c = sim.controller();
  const GrnBatch<float>* grn = grn_of(c);
  const std::size_t channels = channels_.names.size();
  values_.resize(channels);
  for (int i = 0; i < n; ++i) {
    p.x.push_back(static_cast<float>(s.x[i]));
    p.y.push_back(static_cast<float>(s.y[i]));
    const double e = c.output(OutputRole::kExpansion, i), k = c.output(OutputRole::kContraction, i);
    p.activation.push_back(static_cast<float>(e - k));
    std::size_t v = 0;
    if (grn) {
      for (int r = 0; r < kNumInputs; ++r) values_[v++] = grn->inputs()(r, i);
      for (int r = 0; r < grn->num_kept(); ++r) values_[v++] = grn->products()(r, i);
    }
    for (int o = 0; o < kNumOutputs; ++o) values_[v++] = c.output(static_cast<OutputRole>(o), i);
    for (std::size_t k2 = 0; k2 < channels; ++k2) {
      const double q = channels_.max[k2] > 0 ? values_[k2] / channels_.max[k2] : 0.0;
      p.state.push_back(static_cast<std::uint8_t>(std::lround(std::clamp(q, 0.0, 1.0) * 255.0)));
    }
  }
}

}  // namespace animat
