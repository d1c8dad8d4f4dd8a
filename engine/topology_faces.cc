#include "engine/topology_faces.h"

#include <algorithm>
#include <cmath>

namespace animat {
BodyFaces planar_faces(std::span<const double> x, std::span<const double> y, std::span<const Edge> edges) {
  BodyFaces f;
  const int n = static_cast<int>(x.size());
  const int ne = static_cast<int>(edges.size());
  std::vector<std::vector<std::pair<int, int>>> nb(n);  // (neighbour, edge)
  for (int e = 0; e < ne; ++e) {
    nb[edges[e].a].push_back({edges[e].b, e});
    nb[edges[e].b].push_back({edges[e].a, e});
  }
  for (int v = 0; v < n; ++v)
    std::sort(nb[v].begin(), nb[v].end(), [&](auto p, auto q) {
      return std::atan2(y[p.first] - y[v], x[p.first] - x[v]) < std::atan2(y[q.first] - y[v], x[q.first] - x[v]);
    });
  // half-edge id: 2e (a->b), 2e+1 (b->a)
  std::vector<int> face_of(2 * ne, -1);
  std::vector<std::vector<int>> faces_cells, faces_edges;
  std::vector<double> areas;
  for (int h0 = 0; h0 < 2 * ne; ++h0) {
    if (face_of[h0] >= 0) continue;
    std::vector<int> cells, es;
    double twice = 0;
    int h = h0;
    const int id = static_cast<int>(areas.size());
    while (face_of[h] < 0) {
      face_of[h] = id;
      const int e = h / 2;
      const int u = h % 2 ? edges[e].b : edges[e].a, v = h % 2 ? edges[e].a : edges[e].b;
      cells.push_back(u);
      es.push_back(e);
      twice += x[u] * y[v] - x[v] * y[u];
      const auto& l = nb[v];
      int k = 0;
      while (l[k].first != u || l[k].second != e) ++k;
      const auto [w, e2] = l[(k + static_cast<int>(l.size()) - 1) % l.size()];
      h = 2 * e2 + (edges[e2].a == v ? 0 : 1);
      (void)w;
    }
    faces_cells.push_back(cells);
    faces_edges.push_back(es);
    areas.push_back(0.5 * twice);
  }
  int outer = 0;
  for (int i = 0; i < static_cast<int>(areas.size()); ++i)
    if (areas[i] < areas[outer]) outer = i;
  std::vector<bool> on_outline(ne, false);
  for (int i = 0; i < static_cast<int>(areas.size()); ++i) {
    if (i == outer) {
      for (int e : faces_edges[i]) on_outline[e] = true;
      continue;
    }
    if (areas[i] <= 1e-12) continue;
    f.chamber_cells.insert(f.chamber_cells.end(), faces_cells[i].begin(), faces_cells[i].end());
    f.chamber_edges.insert(f.chamber_edges.end(), faces_edges[i].begin(), faces_edges[i].end());
    f.chamber_start.push_back(static_cast<int>(f.chamber_cells.size()));
  }
  for (int e = 0; e < ne; ++e)
    if (on_outline[e]) f.outline.push_back(e);
  return f;
}
}  // namespace animat
