// Random point sets for the topology tests: uniform clouds and the degenerate inputs a growing
// body can produce or that stress the predicates (collinear runs, exact duplicates, integer
// grids with many cocircular quadruples, points on one circle, jittered hexagonal bodies).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "base/rng.h"

namespace animat::test {

struct PointSet {
  std::vector<double> x, y;  // u
  int size() const { return static_cast<int>(x.size()); }
  void add(double px, double py) {
    x.push_back(px);
    y.push_back(py);
  }
};

enum class SetKind { kUniform, kCollinear, kDuplicates, kGrid, kCircle, kHexBody, kCount };

inline std::string kind_name(SetKind k) {
  switch (k) {
    case SetKind::kUniform:
      return "uniform";
    case SetKind::kCollinear:
      return "collinear";
    case SetKind::kDuplicates:
      return "duplicates";
    case SetKind::kGrid:
      return "grid";
    case SetKind::kCircle:
      return "circle";
    case SetKind::kHexBody:
      return "hex body";
    case SetKind::kCount:
      break;
  }
  return "?";
}

// Up to n points of a jittered hexagonal patch around (0, 0), spacing 16 u, in random order.
inline void add_hex_patch(PointSet& s, int n, double jitter, Rng& rng) {
  std::vector<std::pair<double, double>> sites;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b) {
      const double px = 16.0 * (a + 0.5 * b), py = 16.0 * (std::sqrt(3.0) / 2.0) * b;
      if (std::hypot(px, py) < 16.0 * std::sqrt(n / 3.0) + 1.0) sites.emplace_back(px, py);
    }
  for (int i = static_cast<int>(sites.size()) - 1; i > 0; --i)
    std::swap(sites[i], sites[rng.uniform_int(0, i)]);
  for (int i = 0; i < n && i < static_cast<int>(sites.size()); ++i)
    s.add(sites[i].first + rng.uniform(-jitter, jitter),
          sites[i].second + rng.uniform(-jitter, jitter));
}

// A set of exactly n points of the given kind.
inline PointSet random_set(SetKind kind, int n, Rng& rng) {
  PointSet s;
  switch (kind) {
    case SetKind::kUniform:
      while (s.size() < n) s.add(rng.uniform(0.0, 100.0), rng.uniform(0.0, 100.0));
      break;
    case SetKind::kCollinear:
      // Runs along exact lines (horizontal, vertical, 45 degrees on integers) and along a
      // rounded line of random direction, among a few free points.
      while (s.size() < n) {
        const int run = static_cast<int>(rng.uniform_int(1, 8));
        const double x0 = static_cast<double>(rng.uniform_int(0, 60));
        const double y0 = static_cast<double>(rng.uniform_int(0, 60));
        const double angle = rng.uniform(0.0, std::numbers::pi);
        const auto shape = rng.uniform_int(0, 4);
        for (int t = 0; t < run && s.size() < n; ++t) {
          const double step = static_cast<double>(rng.uniform_int(1, 12));
          switch (shape) {
            case 0:
              s.add(x0 + step * t, y0);
              break;
            case 1:
              s.add(x0, y0 + step * t);
              break;
            case 2:
              s.add(x0 + 4.0 * t, y0 + 4.0 * t);
              break;
            case 3:
              s.add(x0 + 7.3 * t * std::cos(angle), y0 + 7.3 * t * std::sin(angle));
              break;
            default:
              s.add(rng.uniform(0.0, 100.0), rng.uniform(0.0, 100.0));
              break;
          }
        }
      }
      break;
    case SetKind::kDuplicates:
      // Free points, then exact copies of earlier points (some cells in triplicate).
      while (s.size() < n) {
        if (s.size() > 0 && rng.bernoulli(0.4)) {
          const auto c = rng.uniform_int(0, s.size() - 1);
          s.add(s.x[c], s.y[c]);
        } else {
          s.add(rng.uniform(0.0, 100.0), rng.uniform(0.0, 100.0));
        }
      }
      break;
    case SetKind::kGrid: {
      // Integer lattice sites (spacing 16 u, exact), drawn with replacement.
      const int side = static_cast<int>(rng.uniform_int(2, 6));
      while (s.size() < n)
        s.add(16.0 * static_cast<double>(rng.uniform_int(0, side)),
              16.0 * static_cast<double>(rng.uniform_int(0, side)));
      break;
    }
    case SetKind::kCircle: {
      // All on one circle up to rounding, plus its centre now and then: every quadruple is
      // cocircular in exact arithmetic, so rounding decides each test.
      const double cx = rng.uniform(-50.0, 50.0), cy = rng.uniform(-50.0, 50.0);
      const double r = rng.uniform(1.0, 60.0);
      if (rng.bernoulli(0.3)) s.add(cx, cy);
      while (s.size() < n) {
        const double a = rng.uniform(0.0, 2.0 * std::numbers::pi);
        s.add(cx + r * std::cos(a), cy + r * std::sin(a));
      }
      break;
    }
    case SetKind::kHexBody:
      add_hex_patch(s, n, rng.uniform(0.0, 4.0), rng);
      while (s.size() < n) s.add(rng.uniform(-80.0, 80.0), rng.uniform(-80.0, 80.0));
      break;
    case SetKind::kCount:
      break;
  }
  return s;
}

// Set number `index` of a test: its kind cycles, its size is 1..max_size, its seed is derived.
struct NumberedSet {
  SetKind kind;
  PointSet points;
};

inline NumberedSet numbered_set(std::uint64_t test_seed, int index, int max_size = 32) {
  Rng rng(derive_seed(test_seed, {static_cast<std::uint64_t>(index)}));
  const auto kind = static_cast<SetKind>(index % static_cast<int>(SetKind::kCount));
  const int n = static_cast<int>(rng.uniform_int(1, max_size));
  return {kind, random_set(kind, n, rng)};
}

}  // namespace animat::test
