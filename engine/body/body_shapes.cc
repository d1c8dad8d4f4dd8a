#include "engine/body/body_shapes.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace animat {

BodyState rows_body(std::span<const int> row_counts, double spacing) {
  BodyState s;
  s.resize(std::accumulate(row_counts.begin(), row_counts.end(), 0));
  const double row_gap = spacing * std::sqrt(3.0) / 2.0;
  int i = 0;
  for (std::size_t r = 0; r < row_counts.size(); ++r)
    for (int k = 0; k < row_counts[r]; ++k, ++i) {
      s.x[i] = static_cast<double>(r) * row_gap;
      s.y[i] = (k - 0.5 * (row_counts[r] - 1)) * spacing;
    }
  s.vx.setZero();
  s.vy.setZero();
  return s;
}

double body_diameter(const StateView& s) {
  double d2 = 0.0;
  for (int i = 0; i < s.num_cells(); ++i)
    for (int j = i + 1; j < s.num_cells(); ++j)
      d2 = std::max(d2,
                    (s.x[i] - s.x[j]) * (s.x[i] - s.x[j]) + (s.y[i] - s.y[j]) * (s.y[i] - s.y[j]));
  return std::sqrt(d2);
}

}  // namespace animat
