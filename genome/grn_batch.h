// GRN dynamics for every cell of a body at once (docs/model.md section 2):
//   c <- clamp(c + dt * (c_max * tanh(a) - decay * c), 0, c_max),   a = W * [products; inputs].
// State is structure-of-arrays, one row per quantity and one column per cell, rows
//   [kept products | inputs | outputs],
// stored row by row: the cells are the vector dimension, so a vector holds one quantity of many
// cells, and only the rows that change (products, outputs) are computed (genome/grn_step.h).
// The weighted sum a and tanh(a) are computed once per regulatory unit and shared by its
// products (their weight rows are the unit's), then once per output.
// The columns are padded to a multiple of kGrnColumns, and every cell's result comes from the
// same operations in the same order, so it depends neither on its position, nor on how many
// cells share the batch, nor on the vector width; a row's result does not depend on its position
// either, which keeps pruned and unpruned networks bit-identical.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "genome/grn_network.h"
#include "genome/grn_step.h"

namespace animat {

template <typename T>
class GrnBatch {
 public:
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  GrnBatch(const Network& net, int max_cells) : max_cells_(max_cells), num_kept_(net.num_kept()) {
    const int nk = num_kept_;
    rows_ = nk + kNumInputs + kNumOutputs;
    updated_ = nk + kNumOutputs;
    cols_ = std::max(1, (max_cells + kGrnColumns - 1) / kGrnColumns) * kGrnColumns;
    // Network::weights has columns [inputs | products] and rows [products | outputs]; here
    // the rows are the activations, the columns the carriers in state order
    // [products | inputs]. The products of one regulatory unit share its activation (their
    // rows of Network::weights are the unit's), so it is computed once per unit: one
    // activation row per kept unit, then one per output. Outputs take no input (0 weights).
    std::vector<int> unit_row(net.units.size(), -1), source;  // source: a row of net.weights
    activation_of_.resize(updated_);
    for (int r = 0; r < nk; ++r) {
      int& a = unit_row[net.products[net.kept[r]].unit];
      if (a < 0) {
        a = static_cast<int>(source.size());
        source.push_back(r);
      }
      activation_of_[r] = a;
    }
    for (int o = 0; o < kNumOutputs; ++o) {
      activation_of_[nk + o] = static_cast<int>(source.size());
      source.push_back(nk + o);
    }
    activations_ = static_cast<int>(source.size());
    Matrix weights = Matrix::Zero(activations_, nk + kNumInputs);
    const auto w = net.weights.cast<T>();
    for (int a = 0; a < activations_; ++a) {
      weights.row(a).head(nk) = w.row(source[a]).segment(kNumInputs, nk);
      if (source[a] < nk) weights.row(a).tail(kNumInputs) = w.row(source[a]).head(kNumInputs);
    }
    // The weights by carrier, zeros left out (most carriers regulate few units).
    col_begin_.assign(nk + kNumInputs + 1, 0);
    for (int k = 0; k < nk + kNumInputs; ++k) {
      for (int a = 0; a < activations_; ++a) {
        if (weights(a, k) == T(0)) continue;
        row_.push_back(a);
        value_.push_back(weights(a, k));
      }
      col_begin_[k + 1] = static_cast<int>(row_.size());
    }

    keep_.assign(updated_, T(1) - T(net.params.dt * net.params.decay));
    dt_c_max_.resize(updated_);
    c_max_.resize(updated_);
    for (int u = 0; u < updated_; ++u) {
      const double c_max = net.c_max[u];
      dt_c_max_[u] = T(net.params.dt * c_max);
      c_max_[u] = T(c_max);
    }

    state_ = Matrix::Zero(rows_, cols_);
    activation_ = Matrix::Zero(activations_, cols_);
    set_silent_inputs(0);
    for (int r = 0; r < nk; ++r)
      if (net.products[net.kept[r]].diffusive) diffusive_rows_.push_back(r);
  }

  int max_cells() const { return max_cells_; }
  int num_cells() const { return num_cells_; }
  // Columns beyond the previous count start at zero concentration.
  void set_num_cells(int n) {
    for (int j = num_cells_; j < n; ++j) state_.col(j).setZero();
    num_cells_ = n;
  }
  int num_kept() const { return num_kept_; }
  const std::vector<int>& diffusive_rows() const { return diffusive_rows_; }

  auto inputs() { return state_.middleRows(num_kept_, kNumInputs).leftCols(num_cells_); }
  auto products() { return state_.topRows(num_kept_).leftCols(num_cells_); }
  auto outputs() { return state_.middleRows(output_row(0), kNumOutputs).leftCols(num_cells_); }
  auto inputs() const { return state_.middleRows(num_kept_, kNumInputs).leftCols(num_cells_); }
  auto products() const { return state_.topRows(num_kept_).leftCols(num_cells_); }
  auto outputs() const {
    return state_.middleRows(output_row(0), kNumOutputs).leftCols(num_cells_);
  }
  T output(int role, int cell) const { return state_(output_row(role), cell); }
  T& input(int role, int cell) { return state_(num_kept_ + role, cell); }

  void copy_cell(int from, int to) { state_.col(to) = state_.col(from); }

  // Inputs whose bit (1 << InputRole) is set are 0 in every cell until the next call and may be
  // left out of the products W * state. A zero carrier adds +-0 to a sum that starts at +0 and
  // so is never -0: the result is bit-identical to multiplying it. A step multiplies two runs
  // of consecutive state rows, the products with the live inputs that follow them, and the
  // rows from the next live input to the last (a silent one between stays in; the phases'
  // masks leave none there).
  void set_silent_inputs(unsigned mask) {
    const auto live = [&](int i) { return !(mask >> i & 1u); };
    int i = 0;
    while (i < kNumInputs && live(i)) ++i;
    end0_ = num_kept_ + i;
    while (i < kNumInputs && !live(i)) ++i;
    int last = kNumInputs;
    while (last > i && !live(last - 1)) --last;
    begin1_ = num_kept_ + i;
    end1_ = num_kept_ + std::max(i, last);
  }

  // One GRN update of every cell. No allocation.
  void step() {
    GrnStepPlan<T> p;
    p.width = (num_cells_ + kGrnColumns - 1) / kGrnColumns * kGrnColumns;
    p.stride = cols_;
    p.activations = activations_;
    p.updated = updated_;
    p.num_kept = num_kept_;
    p.num_inputs = kNumInputs;
    p.col_begin = col_begin_.data();
    p.row = row_.data();
    p.value = value_.data();
    p.end0 = end0_;
    p.begin1 = begin1_;
    p.end1 = end1_;
    p.activation_of = activation_of_.data();
    p.keep = keep_.data();
    p.dt_c_max = dt_c_max_.data();
    p.c_max = c_max_.data();
    grn_step(p, state_.data(), activation_.data());
  }

 private:
  int output_row(int role) const { return num_kept_ + kNumInputs + role; }

  int max_cells_ = 0;
  int num_cells_ = 0;
  int num_kept_ = 0;
  int rows_ = 0;                    // kept products + inputs + outputs
  int updated_ = 0;                 // kept products + outputs: the rows a step computes
  int activations_ = 0;             // kept units + outputs: the weighted sums a step computes
  std::vector<int> activation_of_;  // per updated row, its activation row
  int cols_ = 0;                    // max cells, padded to a whole number of packets
  // The weights (activations x carriers) by carrier: column k's nonzero entries are rows
  // row_[j] with values value_[j], j in [col_begin_[k], col_begin_[k + 1]).
  std::vector<int> col_begin_, row_;
  std::vector<T> value_;
  // Per updated row: 1 - dt * decay, dt * c_max, c_max (the clamp is [0, c_max]).
  std::vector<T> keep_, dt_c_max_, c_max_;
  Matrix state_, activation_;
  std::vector<int> diffusive_rows_;
  // The state rows a step multiplies: [0, end0_) and [begin1_, end1_), in state order.
  int end0_ = 0, begin1_ = 0, end1_ = 0;
};

}  // namespace animat
