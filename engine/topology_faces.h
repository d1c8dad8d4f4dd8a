// Provisional until the topology branch lands.
#pragma once

#include <span>
#include <vector>

#include "engine/topology_gabriel.h"

namespace animat {
struct BodyFaces {
  std::vector<int> outline;
  std::vector<int> chamber_start{0}, chamber_cells, chamber_edges;
  int num_chambers() const { return static_cast<int>(chamber_start.size()) - 1; }
};
BodyFaces planar_faces(std::span<const double> x, std::span<const double> y, std::span<const Edge> edges);
}  // namespace animat
