#include "engine/body/body_topology.h"

#include <cmath>
#include <span>

#include "engine/model/force_laws.h"
#include "engine/topology/topology_faces.h"
#include "engine/topology/topology_gabriel.h"

namespace animat {
namespace {

void build_graph(const BodyState& s, BodyScene& scene, BodyFaces& faces, bool with_chambers,
                 bool walk_chambers) {
  const std::span<const double> x(s.x.data(), s.x.size()), y(s.y.data(), s.y.size());
  scene.num_cells = s.num_cells();
  gabriel_graph(x, y, scene.springs);
  planar_faces(x, y, scene.springs, faces, with_chambers || walk_chambers);
  scene.outline = faces.outline;
  if (with_chambers) {
    scene.chamber_start = faces.chamber_start;
    scene.chamber_cells = faces.chamber_cells;
    scene.chamber_edges = faces.chamber_edges;
  } else {
    scene.chamber_start.assign(1, 0);
    scene.chamber_cells.clear();
    scene.chamber_edges.clear();
  }
}

}  // namespace

void build_development_topology(const BodyState& s, const PhysicsParams& p, BodyScene& scene,
                                BodyFaces& faces, bool walk_chambers) {
  build_graph(s, scene, faces, false, walk_chambers);
  scene.development = true;
  scene.rest0.assign(scene.springs.size(), 2.0 * p.cell_radius);
  scene.chamber_area0.clear();
}

bool update_development_topology(const BodyState& s, const PhysicsParams& p, BodyScene& scene,
                                 BodyFaces& faces, std::vector<Edge>& springs, bool walk_chambers) {
  gabriel_graph(std::span<const double>(s.x.data(), s.x.size()),
                std::span<const double>(s.y.data(), s.y.size()), springs);
  if (scene.development && scene.num_cells == s.num_cells() && springs == scene.springs)
    return false;
  build_development_topology(s, p, scene, faces, walk_chambers);
  return true;
}

void build_adult_topology(const BodyState& s, BodyScene& scene) {
  BodyFaces faces;
  build_adult_topology(s, scene, faces);
}

void build_adult_topology(const BodyState& s, BodyScene& scene, BodyFaces& faces) {
  build_graph(s, scene, faces, true, true);
  scene.development = false;
  scene.rest0.resize(scene.springs.size());
  for (std::size_t e = 0; e < scene.springs.size(); ++e)
    scene.rest0[e] = std::hypot(s.x[scene.springs[e].b] - s.x[scene.springs[e].a],
                                s.y[scene.springs[e].b] - s.y[scene.springs[e].a]);
  scene.chamber_area0.resize(scene.chamber_start.size() - 1);
  for (int c = 0; c < scene.num_chambers(); ++c)
    scene.chamber_area0[c] = chamber_area(scene, c, s.x, s.y);
}

}  // namespace animat
