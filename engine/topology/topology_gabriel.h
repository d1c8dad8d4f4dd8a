// Body topology (docs/model.md section 5): the springs of a body are the edges of the Gabriel graph
// of its cell positions, recomputed every development step.
//
// Definition. Cells i < j are joined iff no third cell k lies in the CLOSED disc with diameter
// p_i p_j, that is, no k with (p_k - p_i) . (p_k - p_j) <= 0, where a cell k at exactly the
// position of p_i or p_j is ignored for that pair.
//  - The closed disc keeps the graph planar on cocircular points: a square's corners give its
//    four sides and no crossing diagonals (each diagonal has the other corners on its circle).
//  - The coincidence rule joins duplicate cells to each other (nothing can lie strictly inside
//    a zero-diameter disc) and lets each keep the neighbours it would have alone; without it a
//    duplicate pair would block every pair it belongs to and detach from the body.
//  - Positions must be finite.
//
// The predicate is evaluated in double precision exactly as written above, term by term (the
// library is compiled without floating-point contraction), by both functions: the fast one
// gives bit for bit the brute-force result, also where rounding decides a near-tie.
#pragma once

#include <span>
#include <vector>

namespace animat {

// A spring between two cells, by cell index, a < b.
struct Edge {
  int a = 0;
  int b = 0;
  bool operator==(const Edge&) const = default;
};

// Gabriel graph of the points (x[i], y[i]) (u), edges sorted by (a, b). `out` is cleared and
// refilled; it reuses its capacity, so once it has held a graph at least this large the call
// does not allocate. A sieve by the cells near each cell decides nearly all pairs eight at a
// time (see BM_GabrielGraph32); sets of over 64 cells scan every pair directly.
void gabriel_graph(std::span<const double> x, std::span<const double> y, std::vector<Edge>& out);

// The literal O(n^3) definition, the reference for tests.
std::vector<Edge> gabriel_graph_brute_force(std::span<const double> x, std::span<const double> y);

}  // namespace animat
