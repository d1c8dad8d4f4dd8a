// What decides each cell's actions every step: the GRN, or a prescribed waveform. The pipeline
// senses the environment, hands each cell its inputs, and reads back the five outputs.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <span>

#include "engine/topology/topology_gabriel.h"
#include "genome/genome_element.h"

namespace animat {

class CellController {
 public:
  virtual ~CellController() = default;
  virtual std::unique_ptr<CellController> clone() const = 0;  // snapshot for tests 2-5

  virtual void set_num_cells(int n) = 0;
  // A division: the daughter `to` copies the mother's internal state.
  virtual void copy_cell(int from, int to) = 0;
  virtual void set_output(OutputRole role, int cell, double value) = 0;
  // The inputs whose bit (1 << InputRole) is set are 0 in every cell from the next step until
  // the next call; a controller may leave them out of its work. Ignoring it is always correct.
  virtual void set_silent_inputs(unsigned /*mask*/) {}

  // One step. inputs: kNumInputs x cells (morphogens, bias, food); springs connect cells for
  // whatever the controller exchanges between them (diffusive products). No allocation.
  virtual void step(int step, const Eigen::MatrixXd& inputs, std::span<const Edge> springs) = 0;
  virtual double output(OutputRole role, int cell) const = 0;
  // output(role, i) of the first out.size() cells, in one call.
  virtual void outputs(OutputRole role, std::span<double> out) const {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = output(role, static_cast<int>(i));
  }
};

}  // namespace animat
