#include "engine/topology/topology_faces.h"

#include <cassert>
#include <cmath>

namespace animat {
namespace {

// Sign of ax * by - ay * bx, exact for the given doubles (barring underflow): the plain
// products decide unless the result is within their rounding error, and then Kahan's
// FMA-based difference, whose relative error is below 1, has the exact sign.
int orientation(double ax, double ay, double bx, double by) {
  const double l = ax * by, r = ay * bx;
  const double det = l - r;
  const double bound = (std::abs(l) + std::abs(r)) * 0x1p-51;  // 4 ulp of the larger product
  if (det > bound) return 1;
  if (det < -bound) return -1;
  const double e = std::fma(-ay, bx, r);  // r - ay * bx, exactly
  const double exact = std::fma(ax, by, -r) + e;
  return (exact > 0) - (exact < 0);
}

// Directions are ordered by angle in [-pi, pi): the lower half-plane [-pi, 0) first, then the
// upper one [0, pi), and within a half-plane by the exact orientation.
inline bool upper(double dx, double dy) {
  return dy > 0 || (dy == 0 && dx > 0);
}

// Half-edge h runs along edge h / 2, from cell a for even h, from cell b for odd h.
inline int edge_of(int h) {
  return h >> 1;
}
inline int twin(int h) {
  return h ^ 1;
}

}  // namespace

void planar_faces(std::span<const double> x, std::span<const double> y, std::span<const Edge> edges,
                  BodyFaces& out, bool chambers) {
  assert(x.size() == y.size());
  const int n = static_cast<int>(x.size());
  const int m = static_cast<int>(edges.size());
  const int num_half = 2 * m;
  for ([[maybe_unused]] const Edge& e : edges) assert(0 <= e.a && e.a < n && 0 <= e.b && e.b < n);
  out.outline.clear();
  out.chamber_start.assign(1, 0);
  out.chamber_cells.clear();
  out.chamber_edges.clear();
  out.boundary_start.assign(1, 0);
  out.boundary_cells.clear();
  out.boundary_edges.clear();

  // Working arrays, carved from one buffer: per cell, per half-edge, per edge.
  out.work_.resize(4 * static_cast<std::size_t>(n) + 2 + 5 * static_cast<std::size_t>(num_half) +
                   m);
  int* w = out.work_.data();
  const auto take = [&w](int count) {
    int* p = w;
    w += count;
    return p;
  };
  int* vertex = take(n);         // merged vertex of each cell: least index at its position
  int* start = take(n + 1);      // outgoing half-edges of v: ring[start[v] .. start[v + 1])
  int* fill = take(n + 1);       // scratch: fill position, then stack
  int* component = take(n);      // component of each vertex, -1 before labelling
  int* origin = take(num_half);  // vertex a half-edge leaves from, -1 for zero-length edges
  int* ring = take(num_half);    // half-edges sorted counter-clockwise around each vertex
  int* next = take(num_half);    // next half-edge along the same face
  int* flags = take(num_half);   // kWalked, kOuter
  int* walk = take(num_half);    // the half-edges of the face being walked
  int* on_outline = take(m);
  constexpr int kWalked = 1, kOuter = 2;

  // Coincident cells joined by zero-length edges become one vertex (union-find whose root is
  // the group's least index, with path halving).
  for (int i = 0; i < n; ++i) vertex[i] = i;
  const auto find = [vertex](int v) {
    while (vertex[v] != v) v = vertex[v] = vertex[vertex[v]];
    return v;
  };
  for (const Edge& e : edges) {
    if (x[e.a] != x[e.b] || y[e.a] != y[e.b]) continue;
    const int ra = find(e.a), rb = find(e.b);
    vertex[ra > rb ? ra : rb] = ra > rb ? rb : ra;
  }
  for (int i = 0; i < n; ++i) vertex[i] = find(i);

  // Outgoing half-edges of each vertex in CSR form.
  for (int v = 0; v <= n; ++v) start[v] = 0;
  for (int e = 0; e < m; ++e) {
    const int ra = vertex[edges[e].a], rb = vertex[edges[e].b];
    origin[2 * e] = ra == rb ? -1 : ra;
    origin[2 * e + 1] = ra == rb ? -1 : rb;
    if (ra != rb) {
      ++start[ra + 1];
      ++start[rb + 1];
    }
  }
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  for (int v = 0; v < n; ++v) fill[v] = start[v];
  for (int h = 0; h < num_half; ++h)
    if (origin[h] >= 0) ring[fill[origin[h]]++] = h;

  // Sort each vertex's half-edges counter-clockwise by angle (insertion sort: a vertex has a
  // handful). Copies of a segment (same direction, same end) come out adjacent, lowest edge
  // first, so both ends keep the same edge for it.
  out.directions_.resize(2 * static_cast<std::size_t>(num_half));
  double* dir = out.directions_.data();
  for (int h = 0; h < num_half; ++h)
    if (origin[h] >= 0) {
      const int o = origin[h], t = origin[twin(h)];
      dir[2 * h] = x[t] - x[o];
      dir[2 * h + 1] = y[t] - y[o];
    }
  const auto before = [&](int g, int h) {
    const double gx = dir[2 * g], gy = dir[2 * g + 1], hx = dir[2 * h], hy = dir[2 * h + 1];
    const bool gu = upper(gx, gy), hu = upper(hx, hy);
    if (gu != hu) return hu;
    const int o = orientation(gx, gy, hx, hy);
    if (o != 0) return o > 0;
    const int tg = origin[twin(g)], th = origin[twin(h)];
    return tg != th ? tg < th : g < h;
  };
  for (int v = 0; v < n; ++v)
    for (int s = start[v] + 1; s < start[v + 1]; ++s) {
      const int h = ring[s];
      int t = s;
      for (; t > start[v] && before(h, ring[t - 1]); --t) ring[t] = ring[t - 1];
      ring[t] = h;
    }

  // One half-edge per segment and end: drop the further copies, compacting the rings.
  int kept = 0;
  for (int v = 0; v < n; ++v) {
    const int first = kept;
    for (int s = start[v]; s < start[v + 1]; ++s) {
      const int h = ring[s];
      if (kept > first && origin[twin(ring[kept - 1])] == origin[twin(h)]) continue;
      ring[kept++] = h;
    }
    start[v] = first;
  }
  start[n] = kept;

  // The face walk leaves each vertex by the half-edge just clockwise of the one it arrived
  // along (the twin of the outgoing one), so that the face stays on its left.
  for (int v = 0; v < n; ++v)
    for (int s = start[v]; s < start[v + 1]; ++s)
      next[twin(ring[s])] = ring[s == start[v] ? start[v + 1] - 1 : s - 1];

  // The outer face of each component lies beside its leftmost vertex (least x, then y), which
  // every other vertex lies right of or above: it is the face left of the half-edge of
  // greatest angle there, the last in counter-clockwise order.
  for (int h = 0; h < num_half; ++h) flags[h] = 0;
  for (int v = 0; v < n; ++v) component[v] = -1;
  int num_components = 0;
  int* stack = fill;
  for (int v0 = 0; v0 < n; ++v0) {
    if (component[v0] >= 0 || start[v0] == start[v0 + 1]) continue;
    const int c = num_components++;
    int top = 0, left = v0;
    component[v0] = c;
    stack[top++] = v0;
    while (top > 0) {
      const int v = stack[--top];
      if (x[v] < x[left] || (x[v] == x[left] && y[v] < y[left])) left = v;
      for (int s = start[v]; s < start[v + 1]; ++s) {
        const int u = origin[twin(ring[s])];
        if (component[u] < 0) {
          component[u] = c;
          stack[top++] = u;
        }
      }
    }
    flags[ring[start[left + 1] - 1]] |= kOuter;
  }

  for (int e = 0; e < m; ++e) on_outline[e] = 0;
  for (int s0 = 0; s0 < kept; ++s0) {
    const int h0 = ring[s0];
    if (flags[h0] & kWalked) continue;
    if (!chambers && !(flags[h0] & kOuter)) continue;
    int length = 0;
    bool outer = false;
    for (int h = h0; !(flags[h] & kWalked); h = next[h]) {
      flags[h] |= kWalked;
      outer = outer || (flags[h] & kOuter);
      walk[length++] = h;
    }
    std::vector<int>* cells = &out.chamber_cells;
    std::vector<int>* sides = &out.chamber_edges;
    std::vector<int>* starts = &out.chamber_start;
    if (outer) {
      cells = &out.boundary_cells;
      sides = &out.boundary_edges;
      starts = &out.boundary_start;
    }
    for (int t = 0; t < length; ++t) {
      cells->push_back(origin[walk[t]]);
      sides->push_back(edge_of(walk[t]));
    }
    const std::span<const int> loop(cells->data() + starts->back(), length);
    if (outer) {
      for (int t = 0; t < length; ++t) on_outline[edge_of(walk[t])] = 1;
    } else if (!(signed_area(x, y, loop) > 0)) {
      // A face of zero computed area (coincident cells not joined by an edge, or a sliver
      // thinner than rounding) is no chamber.
      cells->resize(starts->back());
      sides->resize(starts->back());
      continue;
    }
    starts->push_back(static_cast<int>(cells->size()));
  }
  for (int e = 0; e < m; ++e)
    if (on_outline[e]) out.outline.push_back(e);
}

BodyFaces planar_faces(std::span<const double> x, std::span<const double> y,
                       std::span<const Edge> edges) {
  BodyFaces faces;
  planar_faces(x, y, edges, faces);
  return faces;
}

double signed_area(std::span<const double> x, std::span<const double> y,
                   std::span<const int> loop) {
  const int k = static_cast<int>(loop.size());
  if (k < 3) return 0.0;
  // Relative to the first cell, which keeps the products small where the body is far from the
  // origin.
  const double x0 = x[loop[0]], y0 = y[loop[0]];
  double twice = 0.0;
  for (int t = 1; t + 1 < k; ++t) {
    const double ax = x[loop[t]] - x0, ay = y[loop[t]] - y0;
    const double bx = x[loop[t + 1]] - x0, by = y[loop[t + 1]] - y0;
    twice += ax * by - ay * bx;
  }
  return 0.5 * twice;
}

double outline_area(std::span<const double> x, std::span<const double> y, const BodyFaces& faces) {
  double area = 0.0;
  for (int b = 0; b < faces.num_boundaries(); ++b)
    area -= signed_area(x, y, faces.cells_of_boundary(b));
  return area;
}

}  // namespace animat
