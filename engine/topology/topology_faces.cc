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

constexpr int kWalked = 1, kOuter = 2;  // flags of a half-edge

// The working arrays of one computation, carved from one buffer: per cell, per half-edge, per
// edge.
struct HalfEdges {
  int n = 0, m = 0, num_half = 0;
  int* vertex = nullptr;      // merged vertex of each cell: least index at its position
  int* start = nullptr;       // outgoing half-edges of v: ring[start[v] .. start[v + 1])
  int* fill = nullptr;        // scratch: fill position, then stack
  int* component = nullptr;   // component of each vertex, -1 before labelling
  int* origin = nullptr;      // vertex a half-edge leaves from, -1 for zero-length edges
  int* ring = nullptr;        // half-edges sorted counter-clockwise around each vertex
  int* next = nullptr;        // next half-edge along the same face
  int* flags = nullptr;       // kWalked, kOuter
  int* walk = nullptr;        // the half-edges of the face being walked
  int* on_outline = nullptr;  // per edge
  double* dir = nullptr;      // direction (dx, dy) of each half-edge
  int kept = 0;               // half-edges left in the rings once segment copies are dropped
};

// Coincident cells joined by zero-length edges become one vertex (union-find whose root is the
// group's least index, with path halving).
void merge_coincident_cells(std::span<const double> x, std::span<const double> y,
                            std::span<const Edge> edges, HalfEdges& g) {
  const int n = g.n;
  int* vertex = g.vertex;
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
}

// Outgoing half-edges of each vertex in CSR form.
void collect_rings(std::span<const Edge> edges, HalfEdges& g) {
  const int n = g.n, m = g.m, num_half = g.num_half;
  for (int v = 0; v <= n; ++v) g.start[v] = 0;
  for (int e = 0; e < m; ++e) {
    const int ra = g.vertex[edges[e].a], rb = g.vertex[edges[e].b];
    g.origin[2 * e] = ra == rb ? -1 : ra;
    g.origin[2 * e + 1] = ra == rb ? -1 : rb;
    if (ra != rb) {
      ++g.start[ra + 1];
      ++g.start[rb + 1];
    }
  }
  for (int v = 0; v < n; ++v) g.start[v + 1] += g.start[v];
  for (int v = 0; v < n; ++v) g.fill[v] = g.start[v];
  for (int h = 0; h < num_half; ++h)
    if (g.origin[h] >= 0) g.ring[g.fill[g.origin[h]]++] = h;
}

// Sort each vertex's half-edges counter-clockwise by angle (insertion sort: a vertex has a
// handful). Copies of a segment (same direction, same end) come out adjacent, lowest edge
// first, so both ends keep the same edge for it.
void sort_rings(std::span<const double> x, std::span<const double> y, HalfEdges& g) {
  const int n = g.n, num_half = g.num_half;
  const int* origin = g.origin;
  double* dir = g.dir;
  for (int h = 0; h < num_half; ++h)
    if (origin[h] >= 0) {
      const int o = origin[h], t = origin[twin(h)];
      dir[2 * h] = x[t] - x[o];
      dir[2 * h + 1] = y[t] - y[o];
    }
  const auto before = [&](int a, int b) {
    const double ax = dir[2 * a], ay = dir[2 * a + 1], bx = dir[2 * b], by = dir[2 * b + 1];
    const bool au = upper(ax, ay), bu = upper(bx, by);
    if (au != bu) return bu;
    const int o = orientation(ax, ay, bx, by);
    if (o != 0) return o > 0;
    const int ta = origin[twin(a)], tb = origin[twin(b)];
    return ta != tb ? ta < tb : a < b;
  };
  int* ring = g.ring;
  for (int v = 0; v < n; ++v)
    for (int s = g.start[v] + 1; s < g.start[v + 1]; ++s) {
      const int h = ring[s];
      int t = s;
      for (; t > g.start[v] && before(h, ring[t - 1]); --t) ring[t] = ring[t - 1];
      ring[t] = h;
    }
}

// One half-edge per segment and end: drop the further copies, compacting the rings.
void drop_segment_copies(HalfEdges& g) {
  const int n = g.n;
  int kept = 0;
  for (int v = 0; v < n; ++v) {
    const int first = kept;
    for (int s = g.start[v]; s < g.start[v + 1]; ++s) {
      const int h = g.ring[s];
      if (kept > first && g.origin[twin(g.ring[kept - 1])] == g.origin[twin(h)]) continue;
      g.ring[kept++] = h;
    }
    g.start[v] = first;
  }
  g.start[n] = kept;
  g.kept = kept;
}

// The face walk leaves each vertex by the half-edge just clockwise of the one it arrived along
// (the twin of the outgoing one), so that the face stays on its left.
void link_face_walks(HalfEdges& g) {
  const int n = g.n;
  for (int v = 0; v < n; ++v)
    for (int s = g.start[v]; s < g.start[v + 1]; ++s)
      g.next[twin(g.ring[s])] = g.ring[s == g.start[v] ? g.start[v + 1] - 1 : s - 1];
}

// The outer face of each component lies beside its leftmost vertex (least x, then y), which
// every other vertex lies right of or above: it is the face left of the half-edge of greatest
// angle there, the last in counter-clockwise order. Clears the flags, then sets kOuter on it.
void mark_outer_faces(std::span<const double> x, std::span<const double> y, HalfEdges& g) {
  const int n = g.n, num_half = g.num_half;
  for (int h = 0; h < num_half; ++h) g.flags[h] = 0;
  for (int v = 0; v < n; ++v) g.component[v] = -1;
  int num_components = 0;
  int* stack = g.fill;
  for (int v0 = 0; v0 < n; ++v0) {
    if (g.component[v0] >= 0 || g.start[v0] == g.start[v0 + 1]) continue;
    const int c = num_components++;
    int top = 0, left = v0;
    g.component[v0] = c;
    stack[top++] = v0;
    while (top > 0) {
      const int v = stack[--top];
      if (x[v] < x[left] || (x[v] == x[left] && y[v] < y[left])) left = v;
      for (int s = g.start[v]; s < g.start[v + 1]; ++s) {
        const int u = g.origin[twin(g.ring[s])];
        if (g.component[u] < 0) {
          g.component[u] = c;
          stack[top++] = u;
        }
      }
    }
    g.flags[g.ring[g.start[left + 1] - 1]] |= kOuter;
  }
}

// Walks every face (with `chambers` false the outer ones only) into `out`: an outer face as a
// boundary, whose edges are the outline; a bounded face of positive area as a chamber.
void walk_faces(std::span<const double> x, std::span<const double> y, bool chambers, HalfEdges& g,
                BodyFaces& out) {
  const int m = g.m, kept = g.kept;
  for (int e = 0; e < m; ++e) g.on_outline[e] = 0;
  for (int s0 = 0; s0 < kept; ++s0) {
    const int h0 = g.ring[s0];
    if (g.flags[h0] & kWalked) continue;
    if (!chambers && !(g.flags[h0] & kOuter)) continue;
    int length = 0;
    bool outer = false;
    for (int h = h0; !(g.flags[h] & kWalked); h = g.next[h]) {
      g.flags[h] |= kWalked;
      outer = outer || (g.flags[h] & kOuter);
      g.walk[length++] = h;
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
      cells->push_back(g.origin[g.walk[t]]);
      sides->push_back(edge_of(g.walk[t]));
    }
    const std::span<const int> loop(cells->data() + starts->back(), length);
    if (outer) {
      for (int t = 0; t < length; ++t) g.on_outline[edge_of(g.walk[t])] = 1;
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
    if (g.on_outline[e]) out.outline.push_back(e);
}

}  // namespace

void planar_faces(std::span<const double> x, std::span<const double> y, std::span<const Edge> edges,
                  BodyFaces& out, bool chambers) {
  assert(x.size() == y.size());
  HalfEdges g;
  g.n = static_cast<int>(x.size());
  g.m = static_cast<int>(edges.size());
  g.num_half = 2 * g.m;
  for ([[maybe_unused]] const Edge& e : edges)
    assert(0 <= e.a && e.a < g.n && 0 <= e.b && e.b < g.n);
  out.outline.clear();
  out.chamber_start.assign(1, 0);
  out.chamber_cells.clear();
  out.chamber_edges.clear();
  out.boundary_start.assign(1, 0);
  out.boundary_cells.clear();
  out.boundary_edges.clear();

  // The buffers keep their capacity from one call to the next.
  const std::size_t n = g.n, num_half = g.num_half;
  out.work_.resize(4 * n + 2 + 5 * num_half + g.m);
  int* w = out.work_.data();
  const auto take = [&w](std::size_t count) {
    int* p = w;
    w += count;
    return p;
  };
  g.vertex = take(n);
  g.start = take(n + 1);
  g.fill = take(n + 1);
  g.component = take(n);
  g.origin = take(num_half);
  g.ring = take(num_half);
  g.next = take(num_half);
  g.flags = take(num_half);
  g.walk = take(num_half);
  g.on_outline = take(g.m);
  out.directions_.resize(2 * num_half);
  g.dir = out.directions_.data();

  merge_coincident_cells(x, y, edges, g);
  collect_rings(edges, g);
  sort_rings(x, y, g);
  drop_segment_copies(g);
  link_face_walks(g);
  mark_outer_faces(x, y, g);
  walk_faces(x, y, chambers, g, out);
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
