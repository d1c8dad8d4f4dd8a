// GRN dynamics for every cell of a body at once (MODEL.md section 2):
//   c <- clamp(c + dt * (c_max * tanh(a) - decay * c), 0, c_max),   a = W * [products; inputs].
// State is structure-of-arrays, one column per cell, rows
//   [kept products | inputs | outputs | padding]
// so that the carriers (products, inputs) are one contiguous block for the matrix product and
// the whole column is updated by one vector expression: input rows have zero weights and an
// identity update. The row count is padded to a whole number of SIMD packets and storage is
// aligned, so every row takes the same vector code path and a row's result does not depend on
// its position: that keeps pruned and unpruned networks bit-identical.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "genome/grn_network.h"

namespace animat {

template <typename T>
class GrnBatch {
 public:
  using Matrix = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic>;
  using Array = Eigen::Array<T, Eigen::Dynamic, 1>;
  static constexpr int kPacket = Eigen::internal::packet_traits<T>::size;
  using Packet = Eigen::Matrix<T, kPacket, 1>;
  using PacketMap = Eigen::Map<Packet, Eigen::AlignedMax>;
  using ConstPacketMap = Eigen::Map<const Packet, Eigen::AlignedMax>;

  GrnBatch(const Network& net, int max_cells) : max_cells_(max_cells), num_kept_(net.num_kept()) {
    const int nk = num_kept_;
    const int live = nk + kNumInputs + kNumOutputs;
    rows_ = (live + kPacket - 1) / kPacket * kPacket;
    // Network::weights has columns [inputs | products] and rows [products | outputs].
    weights_ = Matrix::Zero(rows_, nk + kNumInputs);
    const auto w = net.weights.cast<T>();
    weights_.block(0, 0, nk, nk) = w.block(0, kNumInputs, nk, nk);
    weights_.block(0, nk, nk, kNumInputs) = w.block(0, 0, nk, kNumInputs);
    weights_.block(output_row(0), 0, kNumOutputs, nk) = w.block(nk, kNumInputs, kNumOutputs, nk);

    keep_ = Array::Ones(rows_);
    dt_c_max_ = Array::Zero(rows_);
    lo_ = Array::Zero(rows_);
    hi_ = Array::Zero(rows_);
    const T keep = T(1) - T(net.params.dt * net.params.decay);
    for (int r = 0; r < nk; ++r) set_row(r, keep, net.params.dt, net.c_max[r]);
    for (int o = 0; o < kNumOutputs; ++o)
      set_row(output_row(o), keep, net.params.dt, net.c_max[nk + o]);
    lo_.segment(nk, kNumInputs).setConstant(-std::numeric_limits<T>::infinity());
    hi_.segment(nk, kNumInputs).setConstant(std::numeric_limits<T>::infinity());

    state_ = Matrix::Zero(rows_, max_cells);
    activation_ = Matrix::Zero(rows_, max_cells);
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

  // One GRN update of every cell. No allocation. Written packet by packet (fixed-size maps over
  // aligned storage) so the compiler emits one FMA per weight packet and no alignment checks.
  // Four cells share each weight load and keep four independent FMA chains in flight; each
  // cell's sum still runs over the carriers in the same order, whatever the grouping.
  void step() {
    const int n = num_cells_;
    int j = 0;
    for (; j + 4 <= n; j += 4) multiply<4>(j);
    for (; j < n; ++j) multiply<1>(j);
    auto t = Eigen::Map<Eigen::Array<T, Eigen::Dynamic, 1>, Eigen::AlignedMax>(activation_.data(),
                                                                               rows_ * n);
    t = t.tanh();
    for (int j = 0; j < n; ++j) {
      T* c = state_.col(j).data();
      const T* th = activation_.col(j).data();
      for (int o = 0; o < rows_; o += kPacket) {
        PacketMap cp(c + o);
        cp = (ConstPacketMap(keep_.data() + o).array() * cp.array() +
              ConstPacketMap(dt_c_max_.data() + o).array() * ConstPacketMap(th + o).array())
                 .max(ConstPacketMap(lo_.data() + o).array())
                 .min(ConstPacketMap(hi_.data() + o).array())
                 .matrix();
      }
    }
  }

 private:
  // activation(:, j0 .. j0 + G - 1) = weights * state(carriers, j0 .. j0 + G - 1)
  template <int G>
  void multiply(int j0) {
    const int carriers = num_kept_ + kNumInputs;
    const T* s[G];
    for (int g = 0; g < G; ++g) s[g] = state_.col(j0 + g).data();
    for (int o = 0; o < rows_; o += kPacket) {
      Packet acc[G];
      for (int g = 0; g < G; ++g) acc[g].setZero();
      const T* w = weights_.data() + o;
      for (int k = 0; k < carriers; ++k) {
        const ConstPacketMap wk(w + k * rows_);
        for (int g = 0; g < G; ++g) acc[g] += wk * s[g][k];
      }
      for (int g = 0; g < G; ++g) PacketMap(activation_.col(j0 + g).data() + o) = acc[g];
    }
  }

  int output_row(int role) const { return num_kept_ + kNumInputs + role; }
  void set_row(int r, T keep, double dt, double c_max) {
    keep_[r] = keep;
    dt_c_max_[r] = T(dt * c_max);
    hi_[r] = T(c_max);
  }

  int max_cells_ = 0;
  int num_cells_ = 0;
  int num_kept_ = 0;
  int rows_ = 0;  // kept products + inputs + outputs, padded to a multiple of kPacket
  Matrix weights_;
  Array keep_, dt_c_max_, lo_, hi_;  // per row: 1 - dt * decay, dt * c_max, clamp bounds
  Matrix state_, activation_;
  std::vector<int> diffusive_rows_;
};

}  // namespace animat
