// Provisional until the topology branch lands.
#pragma once

#include <span>
#include <vector>

namespace animat {
struct Edge {
  int a = 0;
  int b = 0;
  bool operator==(const Edge&) const = default;
};
void gabriel_graph(std::span<const double> x, std::span<const double> y, std::vector<Edge>& out);
}  // namespace animat
