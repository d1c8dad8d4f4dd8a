#include "engine/topology/topology_gabriel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <vector>

#include "base/rng.h"
#include "tests/engine/topology/topology_test_sets.h"

namespace animat {

void PrintTo(const Edge& e, std::ostream* os) {
  *os << "(" << e.a << ", " << e.b << ")";
}

namespace {

using test::PointSet;

std::vector<Edge> fast(const PointSet& s) {
  std::vector<Edge> out;
  gabriel_graph(s.x, s.y, out);
  return out;
}

// Both implementations, which must agree, on a hand-made set.
std::vector<Edge> both(const PointSet& s) {
  const std::vector<Edge> f = fast(s);
  EXPECT_EQ(f, gabriel_graph_brute_force(s.x, s.y));
  return f;
}

PointSet points(std::initializer_list<std::pair<double, double>> ps) {
  PointSet s;
  for (const auto& [px, py] : ps) s.add(px, py);
  return s;
}

using Edges = std::vector<Edge>;

TEST(GabrielGraph, EmptyAndSingleCellHaveNoEdges) {
  EXPECT_TRUE(both(PointSet{}).empty());
  EXPECT_TRUE(both(points({{3, 4}})).empty());
}

TEST(GabrielGraph, TwoCellsAreJoined) {
  EXPECT_EQ(both(points({{0, 0}, {16, 3}})), (Edges{{0, 1}}));
}

TEST(GabrielGraph, ThreeCollinearCellsGiveAChain) {
  EXPECT_EQ(both(points({{0, 0}, {32, 0}, {16, 0}})), (Edges{{0, 2}, {1, 2}}));
}

// The closed disc: each diagonal has the other two corners on its circle, so neither is an
// edge and the graph stays planar.
TEST(GabrielGraph, SquareGivesItsFourSidesAndNoDiagonal) {
  EXPECT_EQ(both(points({{0, 0}, {16, 0}, {16, 16}, {0, 16}})),
            (Edges{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
}

TEST(GabrielGraph, RightAngleOnTheCircleRulesOutTheHypotenuse) {
  EXPECT_EQ(both(points({{-1, 0}, {1, 0}, {0, 1}})), (Edges{{0, 2}, {1, 2}}));
}

TEST(GabrielGraph, EquilateralTriangleGivesThreeEdges) {
  const double h = 16.0 * std::sqrt(3.0) / 2.0;
  EXPECT_EQ(both(points({{0, 0}, {16, 0}, {8, h}})), (Edges{{0, 1}, {0, 2}, {1, 2}}));
}

// The centroid sees each side under 120 degrees, so it rules out all three sides; each vertex
// sees the other two from the centroid's far side and keeps its spoke.
TEST(GabrielGraph, TriangleWithItsCentroidIsAStar) {
  const double h = 16.0 * std::sqrt(3.0) / 2.0;
  EXPECT_EQ(both(points({{0, 0}, {16, 0}, {8, h}, {8, h / 3.0}})), (Edges{{0, 3}, {1, 3}, {2, 3}}));
}

// The obtuse corner lies in the long side's disc.
TEST(GabrielGraph, ObtuseTriangleLosesItsLongSide) {
  EXPECT_EQ(both(points({{0, 0}, {40, 0}, {20, 4}})), (Edges{{0, 2}, {1, 2}}));
}

TEST(GabrielGraph, DuplicateCellsAreJoinedAndKeepTheirNeighbours) {
  EXPECT_EQ(both(points({{0, 0}, {0, 0}})), (Edges{{0, 1}}));
  EXPECT_EQ(both(points({{0, 0}, {16, 0}, {0, 0}})), (Edges{{0, 1}, {0, 2}, {1, 2}}));
  // Cell 1 sits between 0 and 3 and rules out that pair; 0 and 2 are one position.
  EXPECT_EQ(both(points({{0, 0}, {16, 0}, {0, 0}, {32, 0}})),
            (Edges{{0, 1}, {0, 2}, {1, 2}, {1, 3}}));
  // A duplicate between two cells rules the pair out like a single cell would.
  EXPECT_EQ(both(points({{0, 0}, {32, 0}, {16, 0}, {16, 0}})),
            (Edges{{0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

TEST(GabrielGraph, ThreeCoincidentCellsAreAllJoined) {
  EXPECT_EQ(both(points({{5, 5}, {5, 5}, {5, 5}, {21, 5}})),
            (Edges{{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}));
}

void expect_sorted_and_ordered(const std::vector<Edge>& edges, int n) {
  for (const Edge& e : edges) {
    EXPECT_LE(0, e.a);
    EXPECT_LT(e.a, e.b);
    EXPECT_LT(e.b, n);
  }
  EXPECT_TRUE(std::is_sorted(edges.begin(), edges.end(), [](const Edge& p, const Edge& q) {
    return p.a != q.a ? p.a < q.a : p.b < q.b;
  }));
  EXPECT_TRUE(std::adjacent_find(edges.begin(), edges.end()) == edges.end());
}

TEST(GabrielGraph, FastEqualsBruteForceOnThousandRandomSets) {
  int total_edges = 0;
  for (int index = 0; index < 1000; ++index) {
    const auto [kind, s] = test::numbered_set(0x6AB71E1, index);
    SCOPED_TRACE(testing::Message() << "set " << index << " (" << test::kind_name(kind) << ", "
                                    << s.size() << " cells)");
    const std::vector<Edge> f = fast(s);
    ASSERT_EQ(f, gabriel_graph_brute_force(s.x, s.y));
    expect_sorted_and_ordered(f, s.size());
    total_edges += static_cast<int>(f.size());
  }
  EXPECT_GT(total_edges, 10000);  // the sets are not trivially small
}

// Sizes around the block width and the sieve's 64-cell limit, and the direct scan above it.
TEST(GabrielGraph, FastEqualsBruteForceAtEverySizeUpTo80) {
  for (int n = 1; n <= 80; ++n) {
    for (int kind = 0; kind < static_cast<int>(test::SetKind::kCount); ++kind) {
      Rng rng(
          derive_seed(0x5A2E, {static_cast<std::uint64_t>(n), static_cast<std::uint64_t>(kind)}));
      const PointSet s = test::random_set(static_cast<test::SetKind>(kind), n, rng);
      SCOPED_TRACE(testing::Message()
                   << n << " cells, " << test::kind_name(static_cast<test::SetKind>(kind)));
      ASSERT_EQ(fast(s), gabriel_graph_brute_force(s.x, s.y));
    }
  }
}

// Scales far from model units still give the definition's result: near 1e-163 products
// underflow and the sieve must fall back to the direct scan; near 1e154 squares overflow.
TEST(GabrielGraph, FastEqualsBruteForceAtExtremeScales) {
  for (double scale :
       {1e-300, 1e-170, 1e-163, 1e-162, 1e-158, 1e-120, 1e-6, 1e6, 1e120, 1e153, 1e160, 1e300}) {
    for (int index = 0; index < 300; ++index) {
      auto [kind, s] = test::numbered_set(0x5CA1E, index);
      for (double& v : s.x) v *= scale;
      for (double& v : s.y) v *= scale;
      SCOPED_TRACE(testing::Message() << "scale " << scale << ", set " << index << " ("
                                      << test::kind_name(kind) << ")");
      ASSERT_EQ(fast(s), gabriel_graph_brute_force(s.x, s.y));
    }
  }
}

// Cell 1 is off cell 0 by less than the square root of the least double, so its squared
// distance rounds to 0, yet it lies strictly between cells 0 and 2 and rules that pair out.
TEST(GabrielGraph, ACellWhoseSquaredDistanceUnderflowsStillCounts) {
  PointSet s = points({{0, 0}, {1e-170, 0}, {16, 0}});
  for (int k = 0; k < 6; ++k) s.add(200.0 + 40.0 * k, 300.0 - 25.0 * k * k);
  const std::vector<Edge> edges = both(s);
  EXPECT_TRUE(std::find(edges.begin(), edges.end(), Edge{0, 2}) == edges.end());
  EXPECT_TRUE(std::find(edges.begin(), edges.end(), Edge{0, 1}) != edges.end());
  EXPECT_TRUE(std::find(edges.begin(), edges.end(), Edge{1, 2}) != edges.end());
}

TEST(GabrielGraph, RerunIntoTheSameVectorGivesTheSameEdgesWithoutReallocating) {
  Rng rng(derive_seed(0xBEEF, {1}));
  const PointSet body = test::random_set(test::SetKind::kHexBody, 32, rng);
  std::vector<Edge> out = {{7, 9}, {1, 2}};  // stale contents are discarded
  gabriel_graph(body.x, body.y, out);
  const std::vector<Edge> first = out;
  const Edge* data = out.data();
  const std::size_t capacity = out.capacity();
  gabriel_graph(body.x, body.y, out);
  EXPECT_EQ(out, first);
  EXPECT_EQ(out.data(), data);
  EXPECT_EQ(out.capacity(), capacity);
  const PointSet part = test::random_set(test::SetKind::kHexBody, 20, rng);
  gabriel_graph(part.x, part.y, out);
  EXPECT_EQ(out, gabriel_graph_brute_force(part.x, part.y));
  EXPECT_EQ(out.data(), data);
}

// A body grown cell by cell: the graph is connected at every size, as a Gabriel graph must be.
TEST(GabrielGraph, GraphsOfRandomSetsAreConnected) {
  for (int index = 0; index < 300; ++index) {
    const auto [kind, s] = test::numbered_set(0xC0AA, index);
    const std::vector<Edge> edges = fast(s);
    std::vector<int> parent(s.size());
    for (int i = 0; i < s.size(); ++i) parent[i] = i;
    const auto find = [&](int v) {
      while (parent[v] != v) v = parent[v] = parent[parent[v]];
      return v;
    };
    int components = s.size();
    for (const Edge& e : edges) {
      const int ra = find(e.a), rb = find(e.b);
      if (ra != rb) {
        parent[ra] = rb;
        --components;
      }
    }
    EXPECT_EQ(components, std::min(s.size(), 1))
        << "set " << index << " (" << test::kind_name(kind) << ")";
  }
}

}  // namespace
}  // namespace animat
