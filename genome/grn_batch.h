// GRN dynamics for every cell of a body at once (MODEL.md section 2):
//   c <- clamp(c + dt * (c_max * tanh(a) - decay * c), 0, c_max),   a = W * [inputs; products].
// State is structure-of-arrays: one column per cell. The rows that change (kept products, then
// outputs) are padded to a whole number of SIMD packets and stored aligned, so every row takes
// the same vector code path; a row's result therefore does not depend on its position, which
// is what keeps pruned and unpruned networks bit-identical.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "genome/grn_network.h"

namespace animat {

template <typename T>
class GrnBatch {
 public:
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Array = Eigen::Array<T, Eigen::Dynamic, 1>;
  static constexpr int kPacket = Eigen::internal::packet_traits<T>::size;

  GrnBatch(const Network& net, int max_cells) : max_cells_(max_cells), num_kept_(net.num_kept()) {
    const int live = num_kept_ + kNumOutputs;
    rows_ = (live + kPacket - 1) / kPacket * kPacket;
    const int carriers = kNumInputs + num_kept_;
    weights_ = Matrix::Zero(rows_, carriers);
    weights_.topRows(live) = net.weights.cast<T>();
    c_max_ = Array::Zero(rows_);
    c_max_.head(live) = net.c_max.cast<T>();
    dt_c_max_ = T(net.params.dt) * c_max_;
    keep_ = T(1) - T(net.params.dt * net.params.decay);
    inputs_ = Matrix::Zero(kNumInputs, max_cells);
    dynamic_ = Matrix::Zero(rows_, max_cells);
    activation_ = Matrix::Zero(rows_, max_cells);
    for (int r = 0; r < num_kept_; ++r)
      if (net.products[net.kept[r]].diffusive) diffusive_rows_.push_back(r);
  }

  int max_cells() const { return max_cells_; }
  int num_cells() const { return num_cells_; }
  // Columns beyond the previous count start at zero concentration.
  void set_num_cells(int n) {
    for (int j = num_cells_; j < n; ++j) {
      inputs_.col(j).setZero();
      dynamic_.col(j).setZero();
    }
    num_cells_ = n;
  }
  int num_kept() const { return num_kept_; }
  const std::vector<int>& diffusive_rows() const { return diffusive_rows_; }

  auto inputs() { return inputs_.leftCols(num_cells_); }
  auto products() { return dynamic_.topRows(num_kept_).leftCols(num_cells_); }
  auto outputs() { return dynamic_.middleRows(num_kept_, kNumOutputs).leftCols(num_cells_); }
  auto inputs() const { return inputs_.leftCols(num_cells_); }
  auto products() const { return dynamic_.topRows(num_kept_).leftCols(num_cells_); }
  auto outputs() const { return dynamic_.middleRows(num_kept_, kNumOutputs).leftCols(num_cells_); }
  T output(int role, int cell) const { return dynamic_(num_kept_ + role, cell); }
  T& input(int role, int cell) { return inputs_(role, cell); }

  void copy_cell(int from, int to) {
    inputs_.col(to) = inputs_.col(from);
    dynamic_.col(to) = dynamic_.col(from);
  }

  // One GRN update of every cell. No allocation.
  void step() {
    const int n = num_cells_;
    for (int j = 0; j < n; ++j) {
      auto a = activation_.col(j);
      a = weights_.col(0) * inputs_(0, j);
      for (int k = 1; k < kNumInputs; ++k) a += weights_.col(k) * inputs_(k, j);
      for (int k = 0; k < num_kept_; ++k) a += weights_.col(kNumInputs + k) * dynamic_(k, j);
    }
    for (int j = 0; j < n; ++j) {
      auto c = dynamic_.col(j).array();
      c = (keep_ * c + dt_c_max_ * activation_.col(j).array().tanh()).max(T(0)).min(c_max_);
    }
  }

 private:
  int max_cells_ = 0;
  int num_cells_ = 0;
  int num_kept_ = 0;
  int rows_ = 0;  // kept products + outputs, padded to a multiple of kPacket
  Matrix weights_;
  Array c_max_, dt_c_max_;
  T keep_ = 1;  // 1 - dt * decay
  Matrix inputs_, dynamic_, activation_;
  std::vector<int> diffusive_rows_;
};

}  // namespace animat
