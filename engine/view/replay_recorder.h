// Records an evaluation for viewing: every `stride` steps of each phase (and its first and last
// state) the cells' positions, activation (expansion - contraction) and controller state, and
// each distinct spring layout once. The replay viewer and the SVG frames read this.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/evaluation/evaluation_observer.h"
#include "genome/grn_network.h"

namespace animat {

// Springs as cell pairs, the outline as spring indices, chambers as counter-clockwise cells.
struct ReplayTopology {
  std::vector<int> springs;  // a0, b0, a1, b1, ...
  std::vector<int> outline;
  std::vector<std::vector<int>> chambers;

  bool operator==(const ReplayTopology&) const = default;
};

ReplayTopology topology_of(const BodyScene& scene);

// One phase (development, test 1, tests 2-5): per-cell data concatenated frame after frame.
struct ReplayPhase {
  std::string name;
  std::optional<FoodParticle> food;
  std::string summary;
  std::vector<ReplayTopology> topologies;
  std::vector<int> step, cells, topology;  // per frame
  std::vector<int> first;                  // per frame: index of its first cell in x, y, ...
  std::vector<float> x, y, activation;     // u, u, e - c
  std::vector<std::uint8_t> state;         // per cell, one byte per channel (of channel_max)

  int frames() const { return static_cast<int>(step.size()); }
};

// The recorded per-cell state rows: GRN inputs, kept products and outputs, or the five outputs
// of a controller that is not the GRN.
struct ReplayChannels {
  std::vector<std::string> names;
  std::vector<double> max;  // what byte 255 stands for
};

class ReplayRecorder final : public EvaluationObserver {
 public:
  // net: the decoded network of a GRN controller, to name its products (may be null).
  ReplayRecorder(int stride, const Network* net);

  void begin_phase(std::string_view name, const BodySimulation& sim,
                   const FoodParticle* food) override;
  void after_step(const BodySimulation& sim) override;
  void end_phase(const BodySimulation& sim, std::string_view summary) override;

  const std::vector<ReplayPhase>& phases() const { return phases_; }
  const ReplayChannels& channels() const { return channels_; }
  int stride() const { return stride_; }

 private:
  void record(const BodySimulation& sim);
  void drop_last_frame(ReplayPhase& p) const;

  int stride_;
  const Network* net_;
  ReplayChannels channels_;
  std::vector<ReplayPhase> phases_;
  int phase_start_ = 0;         // simulation step at which the open phase began
  std::vector<double> values_;  // one cell's channel values, reused
};

}  // namespace animat
