// The GRN as a cell controller: every cell runs the same decoded network with its own
// concentrations; diffusive products then move along the springs (docs/model.md sections 2-3).
// T is the precision of the GRN state: float is about 5x faster (vectorised tanh), double
// keeps diffusion conservative to round-off of double.
#pragma once

#include <algorithm>
#include <type_traits>
#include <vector>

#include "engine/body/diffusion.h"
#include "engine/model/cell_controller.h"
#include "engine/model/model_params.h"
#include "genome/grn_batch.h"

namespace animat {

template <typename T>
class GrnController final : public CellController {
 public:
  GrnController(const Network& net, int max_cells, const DiffusionParams& diffusion,
                int max_springs, const SkipParams& skips = {})
      : grn_(net, max_cells), diffusion_(diffusion), skips_(skips), flux_(max_springs) {
    const auto& d = grn_.diffusive_rows();
    for (int r = 0; r < grn_.num_kept(); ++r)
      if (std::find(d.begin(), d.end(), r) == d.end()) still_rows_.push_back(r);
  }

  std::unique_ptr<CellController> clone() const override {
    return std::make_unique<GrnController>(*this);
  }
  void set_num_cells(int n) override { grn_.set_num_cells(n); }
  void copy_cell(int from, int to) override { grn_.copy_cell(from, to); }
  void set_output(OutputRole role, int cell, double value) override {
    grn_.outputs()(static_cast<int>(role), cell) = static_cast<T>(value);
  }
  void set_silent_inputs(unsigned mask) override {
    if (skips_.silent_inputs) grn_.set_silent_inputs(mask);
  }

  void step(int, const Eigen::MatrixXd& inputs, std::span<const Edge> springs) override {
    grn_.inputs() = inputs.leftCols(grn_.num_cells()).template cast<T>();
    grn_.step();
    diffuse_rows(grn_.diffusive_rows(), diffusion_.rate, springs);
    // Without the skip the other products take the same pass at rate 0, which leaves them as
    // they are: the work a simulator does that does not know which products diffuse.
    if (!skips_.diffusive_products_only) diffuse_rows(still_rows_, 0.0, springs);
  }
  double output(OutputRole role, int cell) const override {
    return grn_.output(static_cast<int>(role), cell);
  }
  void outputs(OutputRole role, std::span<double> out) const override {
    const int r = static_cast<int>(role);
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = grn_.output(r, static_cast<int>(i));
  }

  const GrnBatch<T>& grn() const { return grn_; }

 private:
  void diffuse_rows(std::span<const int> rows, double rate, std::span<const Edge> springs) {
    if (rows.empty()) return;
    diffuse(grn_.products(), rows, springs, rate, std::span<T>(flux_.data(), springs.size()));
  }

  GrnBatch<T> grn_;
  DiffusionParams diffusion_;
  SkipParams skips_;             // silent_inputs, diffusive_products_only
  std::vector<int> still_rows_;  // the kept products that do not diffuse
  std::vector<T> flux_;
};

}  // namespace animat
