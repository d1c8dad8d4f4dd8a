// Diffusion along the springs (diffuse() in engine/body/diffusion.h) for float rows of at most 32
// cells with AVX-512: a row lives in two vector registers and the fluxes of up to 96 springs
// in six, so neither the fluxes' reads nor the cells' updates go through memory (the scalar
// loop is bound by each cell's store-to-load chain). Sixteen cells are updated at once, step k
// adding (or subtracting) each cell's k-th spring in spring order: every cell receives the same
// additions in the same order as in the scalar loop, so the result is bit-identical to it
// (tested). Rows go two at a time, sharing the tables' loads. Built only where the compiler
// targets AVX-512.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/topology/topology_gabriel.h"

#if defined(__AVX512F__)
namespace animat {

class DiffusionLanes {
 public:
  static constexpr int kMaxCells = 32;
  static constexpr int kMaxSprings = 96;  // a planar graph on 32 cells has at most 90

  // For each row r in rows (row r at data + r * stride): row[0 .. num_cells) += the fluxes
  // D (c_b - c_a) of every spring (a, b), added at a and subtracted at b, all computed from the
  // row before the call. num_cells <= kMaxCells, springs.size() <= kMaxSprings. Prepares the
  // springs again (allocating) only when they differ from the previous call's.
  void diffuse(float* data, std::ptrdiff_t stride, std::span<const int> rows, int num_cells,
               std::span<const Edge> springs, float rate);

 private:
  void prepare(std::span<const Edge> springs);
  template <int R>
  void diffuse_rows(float* const (&rows)[R], int num_cells, float rate) const;

  std::vector<Edge> springs_;  // the springs the tables were made for
  int steps_ = 0;              // the most springs at one cell
  // Per spring lane (padding: 0 and 0, flux 0): the spring's end cells.
  std::vector<std::int32_t> a_, b_;
  // Per cell register r (cells 16r .. 16r+15) and step k, at (r * steps_ + k): each cell's k-th
  // spring (its lane), the cells that add its flux (end a) and subtract it (end b), and the
  // lane's bits 5 and 6 (which pair of flux registers holds it).
  std::vector<std::int32_t> lane_;
  std::vector<std::uint16_t> plus_, minus_, bit5_, bit6_;
};

}  // namespace animat
#endif  // __AVX512F__
