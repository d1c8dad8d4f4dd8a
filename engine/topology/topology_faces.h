// Faces of a body's planar straight-line graph (docs/model.md section 5): the outline, whose edges
// feel fluid drag, and the chambers (bounded faces), pressurised polygons.
//
// The faces come from a half-edge walk: the edges leaving each cell are sorted by angle (an
// exact orientation test on the coordinate differences, no atan2), and a walk leaves each cell
// by the edge just clockwise of the one it arrived along, so it keeps its face on the left:
// counter-clockwise around a bounded face, clockwise around the outside. A walk may pass a
// cell twice (a tree hanging into a face or off the body) and then goes along the tree's edges
// once in each direction. The outer face of a connected graph is the face beside the leftmost
// cell, facing left; this also holds where there is no bounded face at all (collinear cells, two
// cells), and there its walk is the whole graph, each edge twice.
//
// Coincident cells (the Gabriel graph joins them by a zero-length edge) are merged into one
// vertex, named by its lowest cell index, and edges that join the same two positions are one
// segment, represented by its lowest-index edge. A zero-length edge, or a further copy of a
// segment, is in no face: never in the outline, never a chamber edge. Such an edge has no
// direction, so no normal; its drag and pressure would scale with its length, 0, anyway.
//
// Preconditions: finite positions; edges between valid cell indices, forming a planar graph
// (a Gabriel graph does); coincident cells joined by an edge, else they are two vertices whose
// overlapping edges make the faces near them meaningless (though finite). A graph of several
// components is walked component by component; one lying inside another's chamber does not cut a
// hole in it.
#pragma once

#include <span>
#include <vector>

#include "engine/topology/topology_gabriel.h"

namespace animat {

struct BodyFaces {
  // Indices into the edges with the outer face on at least one side, each once, ascending.
  std::vector<int> outline;
  // Chambers (bounded faces of positive area) in CSR form: chamber c has the cells
  // chamber_cells[chamber_start[c] .. chamber_start[c + 1]) in counter-clockwise order, and
  // chamber_edges over the same range holds the edge from each cell to the next (cyclic).
  std::vector<int> chamber_start{0}, chamber_cells, chamber_edges;
  // The outer face's boundary walk, one per connected component with an edge, same layout,
  // clockwise around the body; an edge with the outer face on both sides appears twice.
  std::vector<int> boundary_start{0}, boundary_cells, boundary_edges;

  int num_chambers() const { return static_cast<int>(chamber_start.size()) - 1; }
  std::span<const int> cells_of_chamber(int c) const {
    return range(chamber_cells, chamber_start, c);
  }
  std::span<const int> edges_of_chamber(int c) const {
    return range(chamber_edges, chamber_start, c);
  }
  int num_boundaries() const { return static_cast<int>(boundary_start.size()) - 1; }
  std::span<const int> cells_of_boundary(int b) const {
    return range(boundary_cells, boundary_start, b);
  }

 private:
  friend void planar_faces(std::span<const double> x, std::span<const double> y,
                           std::span<const Edge> edges, BodyFaces& out, bool chambers);
  static std::span<const int> range(const std::vector<int>& v, const std::vector<int>& start,
                                    int i) {
    return std::span<const int>(v).subspan(start[i], start[i + 1] - start[i]);
  }
  // Working arrays of the last computation, kept for their capacity.
  std::vector<int> work_;
  std::vector<double> directions_;
};

// The faces of the graph with cells at (x[i], y[i]) (u) and the given edges, into `out`: its
// arrays, working ones included, keep their capacity, so refilling the same BodyFaces for a
// body of the same size or smaller does not allocate (it runs every development step).
// With `chambers` false only the outer face is walked (development needs no chambers): the
// outline is the same, the chamber arrays stay empty, and each boundary walk starts at the
// component's leftmost cell.
void planar_faces(std::span<const double> x, std::span<const double> y, std::span<const Edge> edges,
                  BodyFaces& out, bool chambers = true);
BodyFaces planar_faces(std::span<const double> x, std::span<const double> y,
                       std::span<const Edge> edges);

// Shoelace area (u^2) of the polygon through the given cells in order, positive when
// counter-clockwise; 0 for fewer than three cells.
double signed_area(std::span<const double> x, std::span<const double> y, std::span<const int> loop);

// Area (u^2) enclosed by the outer boundary: minus the signed area of each boundary walk,
// summed over components. For a connected graph it equals the sum of the chamber areas.
double outline_area(std::span<const double> x, std::span<const double> y, const BodyFaces& faces);

}  // namespace animat
