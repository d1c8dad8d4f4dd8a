// The prescribed waveform as a cell controller: expansion = max(0, w), contraction = max(0, -w)
// with w the cell's waveform value, no division, no rotation.
#pragma once

#include <vector>

#include "engine/body/controller_waveform.h"
#include "engine/model/cell_controller.h"

namespace animat {

class WaveformController final : public CellController {
 public:
  WaveformController(WaveformParams params, int max_cells)
      : params_(std::move(params)), w_(max_cells, 0.0) {}

  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<WaveformController>(*this);
  }
  void set_num_cells(int n) override { n_ = n; }
  void copy_cell(int, int) override {}
  void set_output(OutputRole, int, double) override {}

  void step(int step, const Eigen::MatrixXd&, std::span<const Edge>) override {
    waveform_activation(params_, step, std::span<double>(w_.data(), n_));
  }
  double output(OutputRole role, int cell) const override {
    if (role == OutputRole::kExpansion) return w_[cell] > 0 ? w_[cell] : 0.0;
    if (role == OutputRole::kContraction) return w_[cell] < 0 ? -w_[cell] : 0.0;
    return 0.0;
  }

 private:
  WaveformParams params_;
  std::vector<double> w_;
  int n_ = 0;
};

}  // namespace animat
