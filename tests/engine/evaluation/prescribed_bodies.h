// Prescribed cell controllers for the assay and viability tests, and the parts that run them:
// the first-party backend and task of the same scene under the waveform controller, with a
// controller of the test's own chosen by scene.controller.
#pragma once

#include <algorithm>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/body/controller_waveform.h"
#include "engine/evaluation/components.h"
#include "plugins/first_party.h"

namespace animat::testing {

// Base of the prescribed controllers: act[i] = e_i - c_i of every cell, set by update().
class Prescribed : public CellController {
 public:
  explicit Prescribed(int max_cells) : act_(max_cells, 0.0) {}
  void set_num_cells(int n) override { n_ = n; }
  void copy_cell(int, int) override {}
  void set_output(OutputRole, int, double) override {}
  double output(OutputRole role, int cell) const override {
    if (role == OutputRole::kExpansion) return std::max(0.0, act_[cell]);
    if (role == OutputRole::kContraction) return std::max(0.0, -act_[cell]);
    return 0.0;
  }

 protected:
  std::vector<double> act_;
  int n_ = 0;
};

// The pulsating swimmer of experiments/crossval_pulsating.yaml (pointed at +x, fast expansion,
// slow contraction) whose cells pulsate more the more food they sense than the body's mean
// (amplitude scaled by 1 + gain, clamped to [0, 2], with gain 1.5 on the nearest cell): the body
// yaws toward the food (with the opposite sign it turns away: measured). `sensing` false: it
// ignores the food input and swims straight.
class TowardFood final : public Prescribed {
 public:
  TowardFood(WaveformParams w, int max_cells, bool sensing, double gain)
      : Prescribed(max_cells), w_(std::move(w)), sensing_(sensing), gain_(gain) {}
  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<TowardFood>(*this);
  }
  void step(int step, const Eigen::MatrixXd& in, std::span<const Edge>) override {
    const auto food = in.row(static_cast<int>(InputRole::kFood)).head(n_);
    const double lo = food.minCoeff(), hi = food.maxCoeff(), mean = food.mean();
    const double w = waveform_value(w_, step, 0.0);
    for (int i = 0; i < n_; ++i) {
      const double rel = sensing_ && hi > lo ? (food[i] - mean) / (hi - lo) : 0.0;
      act_[i] = w * std::clamp(1.0 + gain_ * rel, 0.0, 2.0);
    }
  }

 private:
  WaveformParams w_;
  bool sensing_;
  double gain_;
};

// Pulsates with the waveform until step `until`, then holds every output at 0: a body that
// relaxes once and stops actuating.
class PulseThenStill final : public Prescribed {
 public:
  PulseThenStill(WaveformParams w, int until, int max_cells)
      : Prescribed(max_cells), w_(std::move(w)), until_(until) {}
  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<PulseThenStill>(*this);
  }
  void step(int step, const Eigen::MatrixXd&, std::span<const Edge>) override {
    for (int i = 0; i < n_; ++i) act_[i] = step < until_ ? waveform_value(w_, step, 0.0) : 0.0;
  }

 private:
  WaveformParams w_;
  int until_;
};

using ControllerFactory = std::function<std::unique_ptr<CellController>(const Experiment&)>;

// The first-party parts of the scene under the waveform controller, with `make`'s controller.
class PrescribedParts final : public Parts {
 public:
  PrescribedParts(const Experiment& e, ControllerFactory make) : e_(e), make_(std::move(make)) {
    Experiment waveform = e;
    waveform.scene.controller = "waveform";
    rest_ = first_party_components().parts(waveform);
  }
  std::unique_ptr<PhysicsBackend> backend() const override { return rest_->backend(); }
  std::unique_ptr<CellController> controller(const Genome&) const override { return make_(e_); }
  const TaskRules& task() const override { return rest_->task(); }

 private:
  Experiment e_;
  ControllerFactory make_;
  std::unique_ptr<const Parts> rest_;
};

// The first-party components, plus the controllers named in `prescribed`.
class WithPrescribed final : public Components {
 public:
  explicit WithPrescribed(std::map<std::string, ControllerFactory> prescribed)
      : prescribed_(std::move(prescribed)) {}
  std::unique_ptr<const Parts> parts(const Experiment& e) const override {
    if (const auto it = prescribed_.find(e.scene.controller); it != prescribed_.end())
      return std::make_unique<PrescribedParts>(e, it->second);
    return first_party_components().parts(e);
  }

 private:
  std::map<std::string, ControllerFactory> prescribed_;
};

}  // namespace animat::testing
