#include "engine/topology/topology_faces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>
#include <vector>

#include "engine/topology/topology_gabriel.h"
#include "tests/engine/topology/topology_test_sets.h"

namespace animat {
namespace {

using test::PointSet;
using Edges = std::vector<Edge>;
using Ints = std::vector<int>;

PointSet points(std::initializer_list<std::pair<double, double>> ps) {
  PointSet s;
  for (const auto& [px, py] : ps) s.add(px, py);
  return s;
}

Edges gabriel(const PointSet& s) {
  Edges e;
  gabriel_graph(s.x, s.y, e);
  return e;
}

Ints chamber(const BodyFaces& f, int c) {
  const auto cells = f.cells_of_chamber(c);
  return Ints(cells.begin(), cells.end());
}

// A cyclic sequence rotated to start at its least element, to compare loops whatever cell a
// walk started from.
Ints canonical(Ints loop) {
  std::rotate(loop.begin(), std::min_element(loop.begin(), loop.end()), loop.end());
  return loop;
}

double chamber_area(const PointSet& s, const BodyFaces& f, int c) {
  return signed_area(s.x, s.y, f.cells_of_chamber(c));
}

TEST(SignedArea, ShoelaceIsPositiveCounterClockwise) {
  const PointSet s = points({{0, 0}, {4, 0}, {4, 3}, {0, 3}});
  EXPECT_DOUBLE_EQ(signed_area(s.x, s.y, Ints{0, 1, 2, 3}), 12.0);
  EXPECT_DOUBLE_EQ(signed_area(s.x, s.y, Ints{3, 2, 1, 0}), -12.0);
  EXPECT_DOUBLE_EQ(signed_area(s.x, s.y, Ints{0, 1, 2}), 6.0);
  EXPECT_EQ(signed_area(s.x, s.y, Ints{0, 1}), 0.0);
  EXPECT_EQ(signed_area(s.x, s.y, Ints{}), 0.0);
  // There and back along a path encloses nothing.
  EXPECT_DOUBLE_EQ(signed_area(s.x, s.y, Ints{0, 1, 2, 1}), 0.0);
}

TEST(PlanarFaces, SquareHasOneChamberOfAreaSideSquared) {
  const double side = 16.0;
  const PointSet s = points({{0, 0}, {side, 0}, {side, side}, {0, side}});
  const Edges e = gabriel(s);
  ASSERT_EQ(e.size(), 4u);
  const BodyFaces f = planar_faces(s.x, s.y, e);
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(canonical(chamber(f, 0)), (Ints{0, 1, 2, 3}));  // counter-clockwise
  EXPECT_DOUBLE_EQ(chamber_area(s, f, 0), side * side);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2, 3}));
  ASSERT_EQ(f.num_boundaries(), 1);
  const auto b = f.cells_of_boundary(0);
  EXPECT_EQ(canonical(Ints(b.begin(), b.end())), (Ints{0, 3, 2, 1}));  // clockwise
  EXPECT_DOUBLE_EQ(outline_area(s.x, s.y, f), side * side);
}

TEST(PlanarFaces, EquilateralTriangleIsOneChamberWithAllEdgesOnTheOutline) {
  const double h = 16.0 * std::sqrt(3.0) / 2.0;
  const PointSet s = points({{0, 0}, {16, 0}, {8, h}});
  const BodyFaces f = planar_faces(s.x, s.y, gabriel(s));
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(canonical(chamber(f, 0)), (Ints{0, 1, 2}));
  EXPECT_NEAR(chamber_area(s, f, 0), 0.5 * 16.0 * h, 1e-12);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2}));
  EXPECT_NEAR(outline_area(s.x, s.y, f), 0.5 * 16.0 * h, 1e-12);
}

// The Gabriel graph of a triangle and its centroid is a star: no chamber, and the outer walk
// goes out and back along each spoke.
TEST(PlanarFaces, TriangleWithCentroidIsAStarWithoutChambers) {
  const double h = 16.0 * std::sqrt(3.0) / 2.0;
  const PointSet s = points({{0, 0}, {16, 0}, {8, h}, {8, h / 3.0}});
  const Edges e = gabriel(s);
  ASSERT_EQ(e, (Edges{{0, 3}, {1, 3}, {2, 3}}));
  const BodyFaces f = planar_faces(s.x, s.y, e);
  EXPECT_EQ(f.num_chambers(), 0);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2}));
  ASSERT_EQ(f.num_boundaries(), 1);
  EXPECT_EQ(f.cells_of_boundary(0).size(), 6u);
  EXPECT_EQ(outline_area(s.x, s.y, f), 0.0);
}

TEST(PlanarFaces, CollinearCellsHaveNoChamberAndAnOutlineOfEveryEdge) {
  const PointSet s = points({{0, 0}, {32, 0}, {16, 0}});
  const Edges e = gabriel(s);
  ASSERT_EQ(e.size(), 2u);
  const BodyFaces f = planar_faces(s.x, s.y, e);
  EXPECT_EQ(f.num_chambers(), 0);
  EXPECT_EQ(f.outline, (Ints{0, 1}));
  EXPECT_EQ(f.boundary_edges.size(), 4u);  // each edge from both sides
  EXPECT_EQ(outline_area(s.x, s.y, f), 0.0);
}

TEST(PlanarFaces, TwoCellsAreOneOutlineEdgeWalkedBothWays) {
  const PointSet s = points({{0, 0}, {16, 4}});
  const BodyFaces f = planar_faces(s.x, s.y, gabriel(s));
  EXPECT_EQ(f.num_chambers(), 0);
  EXPECT_EQ(f.outline, (Ints{0}));
  EXPECT_EQ(f.boundary_cells, (Ints{0, 1}));
  EXPECT_EQ(f.boundary_edges, (Ints{0, 0}));
  EXPECT_EQ(outline_area(s.x, s.y, f), 0.0);
}

TEST(PlanarFaces, OneCellAndNoCellsHaveNoFaces) {
  for (const PointSet& s : {PointSet{}, points({{3, 4}})}) {
    const BodyFaces f = planar_faces(s.x, s.y, gabriel(s));
    EXPECT_EQ(f.num_chambers(), 0);
    EXPECT_TRUE(f.outline.empty());
    EXPECT_EQ(f.num_boundaries(), 0);
    EXPECT_EQ(outline_area(s.x, s.y, f), 0.0);
  }
}

// Cell 4 duplicates corner 0. The graph joins them (edge 2) and gives 4 copies of the sides
// at corner 0 (edges 4 and 6). The faces are the square's, named by the lower cell index.
TEST(PlanarFaces, DuplicateCornerIsMergedIntoItsLowestIndexCell) {
  const PointSet s = points({{0, 0}, {16, 0}, {16, 16}, {0, 16}, {0, 0}});
  const Edges e = gabriel(s);
  ASSERT_EQ(e, (Edges{{0, 1}, {0, 3}, {0, 4}, {1, 2}, {1, 4}, {2, 3}, {3, 4}}));
  const BodyFaces f = planar_faces(s.x, s.y, e);
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(canonical(chamber(f, 0)), (Ints{0, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(chamber_area(s, f, 0), 256.0);
  EXPECT_EQ(f.outline, (Ints{0, 1, 3, 5}));
  EXPECT_DOUBLE_EQ(outline_area(s.x, s.y, f), 256.0);
}

TEST(PlanarFaces, TwoCoincidentCellsAloneHaveNoFaces) {
  const PointSet s = points({{5, 5}, {5, 5}});
  const BodyFaces f = planar_faces(s.x, s.y, gabriel(s));
  EXPECT_EQ(f.num_chambers(), 0);
  EXPECT_TRUE(f.outline.empty());
  EXPECT_EQ(f.num_boundaries(), 0);
  EXPECT_EQ(outline_area(s.x, s.y, f), 0.0);
}

// Hand-made planar graphs (not Gabriel graphs): the walk handles any of them.
const PointSet kSquare = points({{0, 0}, {16, 0}, {16, 16}, {0, 16}, {8, 6}, {-10, 8}});
const Edges kSides = {{0, 1}, {1, 2}, {2, 3}, {0, 3}};

Edges with(Edges e, std::initializer_list<Edge> more) {
  e.insert(e.end(), more);
  return e;
}

TEST(PlanarFaces, DiagonalSplitsTheSquareIntoTwoTriangles) {
  const BodyFaces f = planar_faces(kSquare.x, kSquare.y, with(kSides, {{0, 2}}));
  ASSERT_EQ(f.num_chambers(), 2);
  std::set<Ints> loops = {canonical(chamber(f, 0)), canonical(chamber(f, 1))};
  EXPECT_EQ(loops, (std::set<Ints>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_DOUBLE_EQ(chamber_area(kSquare, f, 0), 128.0);
  EXPECT_DOUBLE_EQ(chamber_area(kSquare, f, 1), 128.0);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2, 3}));
}

// A tree hanging into a chamber is walked out and back: the chamber visits corner 0 twice,
// the dangling edge's two sides face each other (their pressure cancels), the area is kept.
TEST(PlanarFaces, EdgeDanglingIntoAChamberIsWalkedBothWays) {
  const BodyFaces f = planar_faces(kSquare.x, kSquare.y, with(kSides, {{0, 4}}));
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(f.cells_of_chamber(0).size(), 6u);
  EXPECT_EQ(std::count(f.chamber_edges.begin(), f.chamber_edges.end(), 4), 2);
  EXPECT_DOUBLE_EQ(chamber_area(kSquare, f, 0), 256.0);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2, 3}));
}

TEST(PlanarFaces, EdgeDanglingOutsideIsOnTheOutlineBothWays) {
  const BodyFaces f = planar_faces(kSquare.x, kSquare.y, with(kSides, {{3, 5}}));
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(canonical(chamber(f, 0)), (Ints{0, 1, 2, 3}));
  EXPECT_EQ(f.outline, (Ints{0, 1, 2, 3, 4}));
  EXPECT_EQ(std::count(f.boundary_edges.begin(), f.boundary_edges.end(), 4), 2);
  EXPECT_DOUBLE_EQ(outline_area(kSquare.x, kSquare.y, f), 256.0);
}

TEST(PlanarFaces, CollinearCellOnASideIsAChamberCorner) {
  const PointSet s = points({{0, 0}, {16, 0}, {16, 16}, {0, 16}, {8, 0}});
  const BodyFaces f = planar_faces(s.x, s.y, Edges{{0, 4}, {1, 4}, {1, 2}, {2, 3}, {0, 3}});
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(canonical(chamber(f, 0)), (Ints{0, 4, 1, 2, 3}));
  EXPECT_DOUBLE_EQ(chamber_area(s, f, 0), 256.0);
  EXPECT_EQ(f.outline.size(), 5u);
}

TEST(PlanarFaces, TwoSquaresSharingASideKeepItOffTheOutline) {
  const PointSet s = points({{0, 0}, {16, 0}, {32, 0}, {0, 16}, {16, 16}, {32, 16}});
  const Edges e = {{0, 1}, {1, 2}, {0, 3}, {1, 4}, {2, 5}, {3, 4}, {4, 5}};
  const BodyFaces f = planar_faces(s.x, s.y, e);
  ASSERT_EQ(f.num_chambers(), 2);
  EXPECT_DOUBLE_EQ(chamber_area(s, f, 0) + chamber_area(s, f, 1), 512.0);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2, 4, 5, 6}));  // all but the shared side, edge 3
}

// Two triangles meeting at one cell: the outer walk passes that cell twice.
TEST(PlanarFaces, TrianglesSharingACellAreTwoChambers) {
  const PointSet s = points({{0, 0}, {-16, -8}, {-16, 8}, {16, -8}, {16, 8}});
  const Edges e = {{0, 1}, {0, 2}, {1, 2}, {0, 3}, {0, 4}, {3, 4}};
  const BodyFaces f = planar_faces(s.x, s.y, e);
  ASSERT_EQ(f.num_chambers(), 2);
  EXPECT_EQ(f.outline.size(), 6u);
  const auto b = f.cells_of_boundary(0);
  EXPECT_EQ(std::count(b.begin(), b.end(), 0), 2);
  EXPECT_DOUBLE_EQ(outline_area(s.x, s.y, f), 256.0);
}

// Each component is walked on its own; a component inside a chamber of another does not cut
// a hole in it (documented limitation).
TEST(PlanarFaces, ComponentsAreWalkedSeparately) {
  const PointSet s = points({{0, 0}, {16, 0}, {16, 16}, {0, 16}, {4, 4}, {8, 4}, {4, 8}});
  const BodyFaces f = planar_faces(s.x, s.y, with(kSides, {{4, 5}, {5, 6}, {4, 6}}));
  EXPECT_EQ(f.num_chambers(), 2);
  EXPECT_EQ(f.num_boundaries(), 2);
  EXPECT_EQ(f.outline.size(), 7u);
  EXPECT_DOUBLE_EQ(outline_area(s.x, s.y, f), 256.0 + 8.0);
}

// Positions as a sortable key, to find coincident cells independently of the code under test.
using Position = std::pair<double, double>;

// The checks every face structure of a Gabriel graph must pass, in terms of distinct positions
// (coincident cells are one vertex; among edges joining the same two positions only the
// lowest-index one counts; zero-length edges do not count).
void expect_valid_faces(const PointSet& s, const Edges& edges, const BodyFaces& f) {
  const int m = static_cast<int>(edges.size());
  std::map<Position, int> vertex;  // position -> its lowest cell index
  for (int i = 0; i < s.size(); ++i) vertex.try_emplace({s.x[i], s.y[i]}, i);
  const auto rep = [&](int i) { return vertex.at({s.x[i], s.y[i]}); };
  std::map<std::pair<int, int>, int> segment;  // (rep a, rep b) -> lowest edge index
  for (int e = 0; e < m; ++e) {
    const int a = rep(edges[e].a), b = rep(edges[e].b);
    if (a != b) segment.try_emplace({std::min(a, b), std::max(a, b)}, e);
  }
  std::vector<int> expected_sides(m, 0);
  for (const auto& [key, e] : segment) expected_sides[e] = 2;

  // Every counted edge has exactly two face sides (chambers plus outer walk), no other edge any.
  std::vector<int> sides(m, 0);
  for (int e : f.chamber_edges) ++sides.at(e);
  for (int e : f.boundary_edges) ++sides.at(e);
  EXPECT_EQ(sides, expected_sides);

  // Outline: valid, ascending, each once, and exactly the edges of the outer walk.
  std::set<int> walked(f.boundary_edges.begin(), f.boundary_edges.end());
  EXPECT_EQ(f.outline, Ints(walked.begin(), walked.end()));
  for (int e : f.outline) {
    EXPECT_GE(e, 0);
    EXPECT_LT(e, m);
  }
  // Each walk steps along its edges: the edge from each cell to the next joins them.
  const auto expect_steps = [&](const std::vector<int>& start, const Ints& cells, const Ints& via) {
    ASSERT_EQ(cells.size(), via.size());
    for (std::size_t w = 0; w + 1 < start.size(); ++w)
      for (int t = start[w]; t < start[w + 1]; ++t) {
        const int next = t + 1 < start[w + 1] ? t + 1 : start[w];
        const Edge& e = edges.at(via[t]);
        EXPECT_EQ(std::minmax(rep(e.a), rep(e.b)), std::minmax(cells[t], cells[next]));
        EXPECT_EQ(rep(cells[t]), cells[t]);  // cells named by their lowest index
      }
  };
  expect_steps(f.chamber_start, f.chamber_cells, f.chamber_edges);
  expect_steps(f.boundary_start, f.boundary_cells, f.boundary_edges);

  // Euler for a connected planar graph, the outer face included.
  const int num_vertices = static_cast<int>(vertex.size());
  if (num_vertices > 0) {
    EXPECT_EQ(num_vertices - static_cast<int>(segment.size()) + f.num_chambers() + 1, 2);
    EXPECT_EQ(f.num_boundaries(), num_vertices > 1 ? 1 : 0);
  }

  // Chambers are counter-clockwise with positive area, and tile the inside of the outline.
  double sum = 0.0;
  for (int c = 0; c < f.num_chambers(); ++c) {
    const double a = chamber_area(s, f, c);
    EXPECT_TRUE(std::isfinite(a));
    EXPECT_GT(a, 0.0);
    sum += a;
  }
  const double outline = outline_area(s.x, s.y, f);
  EXPECT_TRUE(std::isfinite(outline));
  EXPECT_NEAR(sum, outline, 1e-9 * std::max(outline, 1.0));
}

TEST(PlanarFaces, FacesOfThousandRandomGabrielGraphsAreConsistent) {
  int chambers = 0;
  for (int index = 0; index < 1000; ++index) {
    const auto [kind, s] = test::numbered_set(0xFACE5, index);
    SCOPED_TRACE(testing::Message() << "set " << index << " (" << test::kind_name(kind) << ", "
                                    << s.size() << " cells)");
    const Edges edges = gabriel(s);
    const BodyFaces f = planar_faces(s.x, s.y, edges);
    expect_valid_faces(s, edges, f);
    chambers += f.num_chambers();
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_GT(chambers, 5000);  // the sets do have chambers to check
}

// Development walks only the outer face: the outline must be the full walk's, every boundary
// the same cycle (possibly from another start), and no chamber reported.
TEST(PlanarFaces, OuterFaceAloneGivesTheSameOutline) {
  int walks = 0;
  for (int index = 0; index < 1000; ++index) {
    const auto [kind, s] = test::numbered_set(0xFACE5, index);
    SCOPED_TRACE(testing::Message() << "set " << index << " (" << test::kind_name(kind) << ")");
    const Edges edges = gabriel(s);
    const BodyFaces all = planar_faces(s.x, s.y, edges);
    BodyFaces outer;
    planar_faces(s.x, s.y, edges, outer, false);
    EXPECT_EQ(outer.outline, all.outline);
    EXPECT_EQ(outer.num_chambers(), 0);
    ASSERT_EQ(outer.num_boundaries(), all.num_boundaries());
    for (int b = 0; b < all.num_boundaries(); ++b) {
      const std::span<const int> a = all.cells_of_boundary(b), o = outer.cells_of_boundary(b);
      ASSERT_EQ(a.size(), o.size());
      if (a.empty()) continue;
      // The same cyclic sequence: rotate o to the position of a's first half-edge.
      bool same = false;
      for (std::size_t r = 0; r < o.size() && !same; ++r) {
        same = true;
        for (std::size_t t = 0; t < a.size() && same; ++t) same = a[t] == o[(t + r) % o.size()];
      }
      EXPECT_TRUE(same) << "boundary " << b;
      ++walks;
    }
    if (testing::Test::HasFailure()) break;
  }
  EXPECT_GT(walks, 900);
}

// With duplicates, the faces are those of the set without them, named by the lowest index of
// each position.
TEST(PlanarFaces, DuplicatesGiveTheFacesOfTheDistinctPositions) {
  for (int index = 0; index < 300; ++index) {
    Rng rng(derive_seed(0xD0B1E, {static_cast<std::uint64_t>(index)}));
    const PointSet s =
        test::random_set(index % 2 ? test::SetKind::kDuplicates : test::SetKind::kGrid,
                         static_cast<int>(rng.uniform_int(2, 32)), rng);
    SCOPED_TRACE(testing::Message() << "set " << index);
    PointSet distinct;
    Ints original;  // distinct index -> lowest cell index at that position
    std::map<Position, int> seen;
    for (int i = 0; i < s.size(); ++i)
      if (seen.try_emplace({s.x[i], s.y[i]}, i).second) {
        distinct.add(s.x[i], s.y[i]);
        original.push_back(i);
      }
    const Edges edges = gabriel(s);
    const BodyFaces f = planar_faces(s.x, s.y, edges);
    const Edges distinct_edges = gabriel(distinct);
    const BodyFaces g = planar_faces(distinct.x, distinct.y, distinct_edges);

    std::set<Ints> loops_f, loops_g;
    for (int c = 0; c < f.num_chambers(); ++c) loops_f.insert(canonical(chamber(f, c)));
    for (int c = 0; c < g.num_chambers(); ++c) {
      Ints loop = chamber(g, c);
      for (int& v : loop) v = original[v];
      loops_g.insert(canonical(loop));
    }
    EXPECT_EQ(loops_f, loops_g);
    std::set<Edge, bool (*)(const Edge&, const Edge&)> outline_f(
        [](const Edge& p, const Edge& q) { return std::pair(p.a, p.b) < std::pair(q.a, q.b); });
    auto outline_g = outline_f;
    for (int e : f.outline) outline_f.insert(edges[e]);
    for (int e : g.outline)
      outline_g.insert({original[distinct_edges[e].a], original[distinct_edges[e].b]});
    EXPECT_TRUE(outline_f == outline_g);
    EXPECT_DOUBLE_EQ(outline_area(s.x, s.y, f), outline_area(distinct.x, distinct.y, g));
  }
}

// A needle-thin Gabriel triangle (apex angle 2e-9 rad, mirror-symmetric about the diagonal so
// that both long sides have exactly the same length) is still one chamber.
TEST(PlanarFaces, NeedleTriangleIsOneChamber) {
  const double b = 16.0 / std::sqrt(2.0), a = b * (1.0 + 1e-9);
  const PointSet s = points({{0, 0}, {a, b}, {b, a}});
  const Edges e = gabriel(s);
  ASSERT_EQ(e.size(), 3u);
  const BodyFaces f = planar_faces(s.x, s.y, e);
  ASSERT_EQ(f.num_chambers(), 1);
  EXPECT_EQ(canonical(chamber(f, 0)), (Ints{0, 1, 2}));
  expect_valid_faces(s, e, f);
}

// Cells 1 and 2 lie in almost the same direction from cell 0: the plain cross product of the
// two directions rounds to 0, the exact one says cell 2 is clockwise of cell 1. Only the exact
// order walks the sliver clockwise (0, 1, 2) on the outside. Its area (3e-17 u^2) rounds to 0,
// so it is no chamber.
TEST(PlanarFaces, AngularOrderIsExactForNearlyParallelEdges) {
  const PointSet s = points({{0, 0}, {1.0 / 3.0, 1}, {1, 3}, {-1, 0}});
  ASSERT_EQ((1.0 / 3.0) * 3.0 - 1.0 * 1.0, 0.0);
  const BodyFaces f = planar_faces(s.x, s.y, Edges{{0, 1}, {0, 2}, {1, 2}, {0, 3}});
  EXPECT_EQ(f.num_chambers(), 0);
  EXPECT_EQ(f.outline, (Ints{0, 1, 2, 3}));
  ASSERT_EQ(f.num_boundaries(), 1);
  const Ints& b = f.boundary_cells;
  ASSERT_EQ(b.size(), 5u);
  const auto at = std::find(b.begin(), b.end(), 1);
  ASSERT_NE(at, b.end());
  EXPECT_EQ(b[(at - b.begin() + 1) % 5], 2);
}

void expect_same_faces(const BodyFaces& f, const BodyFaces& g) {
  EXPECT_EQ(f.outline, g.outline);
  EXPECT_EQ(f.chamber_start, g.chamber_start);
  EXPECT_EQ(f.chamber_cells, g.chamber_cells);
  EXPECT_EQ(f.chamber_edges, g.chamber_edges);
  EXPECT_EQ(f.boundary_start, g.boundary_start);
  EXPECT_EQ(f.boundary_cells, g.boundary_cells);
  EXPECT_EQ(f.boundary_edges, g.boundary_edges);
}

TEST(PlanarFaces, RefillingReusesTheArraysAndGivesTheSameFaces) {
  Rng rng(derive_seed(0x4EF111, {1}));
  const PointSet body = test::random_set(test::SetKind::kHexBody, 32, rng);
  const PointSet part = test::random_set(test::SetKind::kHexBody, 20, rng);
  const Edges body_edges = gabriel(body), part_edges = gabriel(part);
  BodyFaces g;
  planar_faces(body.x, body.y, body_edges, g);
  planar_faces(body.x, body.y, body_edges, g);
  expect_same_faces(planar_faces(body.x, body.y, body_edges), g);
  const int* outline = g.outline.data();
  const int* chambers = g.chamber_cells.data();
  const int* boundary = g.boundary_cells.data();
  planar_faces(part.x, part.y, part_edges, g);
  expect_same_faces(planar_faces(part.x, part.y, part_edges), g);
  EXPECT_EQ(g.outline.data(), outline);
  EXPECT_EQ(g.chamber_cells.data(), chambers);
  EXPECT_EQ(g.boundary_cells.data(), boundary);
}

}  // namespace
}  // namespace animat
