// The sieve of topology_gabriel.cc, included once per instruction set inside its own namespace
// and `#pragma GCC target` region: GCC lowers vector-extension types for a function's own
// target before inlining, so every helper must be compiled for the target of its caller.
// No includes here.

// Cells per vector: one register of doubles of the target (ANIMAT_SIEVE_BLOCK, set by the
// includer: 8 for AVX-512, 4 for AVX2, 2 for SSE2; wider vectors than the target's are
// lowered to scalar code and spills).
constexpr int kBlock = ANIMAT_SIEVE_BLOCK;
using Doubles = double __attribute__((vector_size(kBlock * sizeof(double))));
using Mask = long long __attribute__((vector_size(kBlock * sizeof(long long))));
#if ANIMAT_SIEVE_BLOCK == 8
constexpr Mask kLane = {0, 1, 2, 3, 4, 5, 6, 7};
#elif ANIMAT_SIEVE_BLOCK == 4
constexpr Mask kLane = {0, 1, 2, 3};
#else
constexpr Mask kLane = {0, 1};
#endif

// The sieve keeps one bit per cell in a 64-bit word, so it takes up to 64 cells (a body has at
// most 32); larger sets get the direct scan for every pair, still exact.
constexpr int kMaxSieved = 64;
constexpr int kMaxBlocks = kMaxSieved / kBlock;

// Near cells of p_i: those within 1.5 times the distance of its nearest neighbour (the factor
// is squared). In jittered hexagonal bodies their sieve typically leaves just the edges, all
// within the covered distance. Only speed depends on it, never the result: a larger
// factor sieves with more cells, a smaller one sends more survivors to the direct scan.
constexpr double kNearFactorSq = 2.25;

// Margin on the covered distance for rounding: a cell that passes the floating-point test lies
// in the exact disc enlarged by a few ulps, so at most (1 + 1e-14) times as far from p_i as p_j
// is. The margin is 1e5 times that; it can only send a pair to the direct scan.
constexpr double kCoveredMargin = 1.0 - 1e-9;
// Below this nearest squared distance (u^2) products lose precision to underflow and the
// rounding argument fails (seen at coordinates of 1e-163 u). Overflow needs no guard: a cell
// too far for its squared distance to be finite is in no disc that matters, and where the
// near radius itself is infinite every cell is near.
constexpr double kMinSafeSq = 1e-250;

inline Doubles load(const double* p) {
  Doubles v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

// Lane l set in the mask -> bit l.
inline unsigned bits(Mask m) {
  unsigned r = 0;
  for (int l = 0; l < kBlock; ++l) r |= static_cast<unsigned>(m[l] & 1) << l;
  return r;
}

// The least lane, by a tree rather than a chain on every row's critical path.
inline double min_lane(Doubles v) {
  double m[kBlock];
  for (int l = 0; l < kBlock; ++l) m[l] = v[l];
  for (int half = kBlock / 2; half >= 1; half /= 2)
    for (int l = 0; l < half; ++l) m[l] = m[l + half] < m[l] ? m[l + half] : m[l];
  return m[0];
}

// Start of the block of cells [k, k + kBlock), for n >= kBlock: the last block is aligned to
// the end of the arrays and may repeat cells of the one before, which every use tolerates
// (testing a cell twice gives the same answer twice).
inline int block_base(int k, int n) {
  return k < n - kBlock ? k : n - kBlock;
}

// Whether some cell rules out the pair (i, j): all cells, a block at a time, stopping at the
// first witness. Lanes flagged by the dot product, other than i and j themselves, are
// confirmed by blocks(), which applies the coincidence rule.
bool pair_blocked(const double* x, const double* y, int n, int i, int j) {
  const double xi = x[i], yi = y[i], xj = x[j], yj = y[j];
  for (int k = 0; k < n; k += kBlock) {
    const int base = block_base(k, n);
    const Doubles xk = load(x + base), yk = load(y + base);
    const Doubles dot = (xk - xi) * (xk - xj) + (yk - yi) * (yk - yj);
    const Mask index = kLane + base;
    for (unsigned flagged = bits((dot <= 0.0) & (index != i) & (index != j)); flagged != 0;
         flagged &= flagged - 1) {
      const int c = base + std::countr_zero(flagged);
      if (blocks(x[c], y[c], xi, yi, xj, yj)) return true;
    }
  }
  return false;
}

// The cells of a set of 8..64, as blocks.
struct Blocks {
  int num = 0;
  int base[kMaxBlocks];
  Doubles x[kMaxBlocks], y[kMaxBlocks];
};

// One row of the sieve: the cells j > i that no cell near p_i rules out, as bits, and the
// covered distance (squared, u^2): such a survivor that close to p_i is an edge, as any cell
// that could rule it out lies within the near radius and was tried. Negative where that cannot
// be guaranteed.
struct Row {
  std::uint64_t open;
  double covered_sq;
};

Row sieve_row(const double* x, const double* y, int i, const Blocks& cells) {
  const double xi = x[i], yi = y[i];
  Doubles d2[kMaxBlocks];
  Doubles nearest = Doubles{} + std::numeric_limits<double>::infinity();
  Mask underflow = {};  // a cell off p_i whose squared distance rounds to 0 would be missed
  for (int b = 0; b < cells.num; ++b) {
    const Doubles dx = cells.x[b] - xi, dy = cells.y[b] - yi;
    d2[b] = dx * dx + dy * dy;
    nearest = (d2[b] > 0.0 && d2[b] < nearest) ? d2[b] : nearest;
    underflow |= (d2[b] == 0.0) & ((dx != 0.0) | (dy != 0.0));
  }
  const double nearest_sq = min_lane(nearest);
  const double near_sq = nearest_sq * kNearFactorSq;
  const bool safe = bits(underflow) == 0 && nearest_sq >= kMinSafeSq;

  // Near cells have d2 > 0, so none is at p_i and the lane test needs only the rule for p_j.
  std::uint64_t near = 0;
  Mask alive[kMaxBlocks];
  for (int b = 0; b < cells.num; ++b) {
    near |= std::uint64_t{bits((d2[b] > 0.0) & (d2[b] <= near_sq))} << cells.base[b];
    alive[b] = kLane + cells.base[b] > i;
  }
  for (; near != 0; near &= near - 1) {
    const int k = std::countr_zero(near);
    const double xk = x[k], yk = y[k];
    const double dxi = xk - xi, dyi = yk - yi;
    for (int b = 0; b < cells.num; ++b) {
      const Doubles dot = dxi * (xk - cells.x[b]) + dyi * (yk - cells.y[b]);
      const Mask at_j = (cells.x[b] == xk) & (cells.y[b] == yk);
      alive[b] &= ~((dot <= 0.0) & ~at_j);
    }
  }
  std::uint64_t open = 0;
  for (int b = 0; b < cells.num; ++b) open |= std::uint64_t{bits(alive[b])} << cells.base[b];
  return {open, safe ? near_sq * kCoveredMargin : -1.0};
}

void gabriel_graph(std::span<const double> x, std::span<const double> y, std::vector<Edge>& out) {
  assert(x.size() == y.size());
  out.clear();
  const int n = static_cast<int>(x.size());
  if (n < kBlock) {
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        bool empty = true;
        for (int k = 0; k < n && empty; ++k) empty = !blocks(x[k], y[k], x[i], y[i], x[j], y[j]);
        if (empty) out.push_back({i, j});
      }
    return;
  }
  if (n > kMaxSieved) {
    for (int i = 0; i < n - 1; ++i)
      for (int j = i + 1; j < n; ++j)
        if (!pair_blocked(x.data(), y.data(), n, i, j)) out.push_back({i, j});
    return;
  }
  Blocks cells;
  cells.num = (n + kBlock - 1) / kBlock;
  for (int b = 0; b < cells.num; ++b) {
    cells.base[b] = block_base(b * kBlock, n);
    cells.x[b] = load(x.data() + cells.base[b]);
    cells.y[b] = load(y.data() + cells.base[b]);
  }
  // All rows first, then the survivors: rows are independent, so the processor overlaps them.
  Row rows[kMaxSieved];
  for (int i = 0; i < n - 1; ++i) rows[i] = sieve_row(x.data(), y.data(), i, cells);
  for (int i = 0; i < n - 1; ++i) {
    for (std::uint64_t open = rows[i].open; open != 0; open &= open - 1) {
      const int j = std::countr_zero(open);
      const double dx = x[j] - x[i], dy = y[j] - y[i];
      if (dx * dx + dy * dy <= rows[i].covered_sq || !pair_blocked(x.data(), y.data(), n, i, j))
        out.push_back({i, j});
    }
  }
}

