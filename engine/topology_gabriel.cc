#include "engine/topology_gabriel.h"

namespace animat {
void gabriel_graph(std::span<const double> x, std::span<const double> y, std::vector<Edge>& out) {
  out.clear();
  const int n = static_cast<int>(x.size());
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      bool ok = true;
      for (int k = 0; k < n && ok; ++k) {
        if (k == i || k == j) continue;
        if ((x[k] == x[i] && y[k] == y[i]) || (x[k] == x[j] && y[k] == y[j])) continue;
        if ((x[k] - x[i]) * (x[k] - x[j]) + (y[k] - y[i]) * (y[k] - y[j]) <= 0.0) ok = false;
      }
      if (ok) out.push_back({i, j});
    }
}
}  // namespace animat
