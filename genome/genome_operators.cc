#include "genome/genome_operators.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace animat {
namespace {

int size_of(const Genome& g) {
  return static_cast<int>(g.elements.size());
}

// Reflects x into [lo, hi] (repeatedly, so any finite step lands inside).
double reflect(double x, double lo, double hi) {
  const double w = hi - lo;
  if (w <= 0) return lo;
  double t = std::fmod(x - lo, 2 * w);
  if (t < 0) t += 2 * w;
  return lo + (t <= w ? t : 2 * w - t);
}

}  // namespace

void duplicate_segment(Genome& g, const MutationParams& p, Rng& rng) {
  const int n = size_of(g);
  if (n == 0) return;
  const int len = static_cast<int>(rng.uniform_int(1, std::min(p.segment_max, n)));
  if (n + len > p.max_elements) return;
  const auto from = rng.uniform_int(0, n - len);
  const auto to = rng.uniform_int(0, n);
  const std::vector<Element> seg(g.elements.begin() + from, g.elements.begin() + from + len);
  g.elements.insert(g.elements.begin() + to, seg.begin(), seg.end());
}

void delete_segment(Genome& g, const MutationParams& p, Rng& rng) {
  const int n = size_of(g);
  const int room = n - p.min_elements;
  if (room <= 0) return;
  const int len = static_cast<int>(rng.uniform_int(1, std::min(p.segment_max, room)));
  const auto from = rng.uniform_int(0, n - len);
  g.elements.erase(g.elements.begin() + from, g.elements.begin() + from + len);
}

void point_mutate(Genome& g, const MutationParams& p, Rng& rng) {
  static constexpr ElementType kRegular[] = {ElementType::kPromoter, ElementType::kTf,
                                             ElementType::kDiffusive};
  for (Element& e : g.elements) {
    if (!is_special(e.type) && rng.bernoulli(p.p_type)) {
      const auto cur =
          std::find(std::begin(kRegular), std::end(kRegular), e.type) - std::begin(kRegular);
      e.type = kRegular[(cur + rng.uniform_int(1, 2)) % 3];
    }
    if (rng.bernoulli(p.p_sign)) e.sign = static_cast<std::int8_t>(-e.sign);
    if (rng.bernoulli(p.p_coord))
      for (double& c : e.coords)
        c = reflect(c + p.coord_sigma * rng.normal(), p.coord_min, p.coord_max);
  }
}

void mutate(Genome& g, const MutationParams& p, Rng& rng) {
  if (rng.bernoulli(p.p_duplication)) duplicate_segment(g, p, rng);
  if (rng.bernoulli(p.p_deletion)) delete_segment(g, p, rng);
  point_mutate(g, p, rng);
}

Genome crossover(const Genome& a, const Genome& b, const MutationParams& p, Rng& rng) {
  std::vector<double> cuts(std::max(0, p.crossover_points));
  for (double& c : cuts) c = rng.uniform();
  std::sort(cuts.begin(), cuts.end());
  cuts.push_back(1.0);

  Genome child;
  double start = 0.0;
  for (std::size_t s = 0; s < cuts.size(); ++s) {
    const Genome& src = s % 2 == 0 ? a : b;
    const auto n = static_cast<double>(src.elements.size());
    const auto lo = static_cast<std::ptrdiff_t>(std::floor(start * n));
    const auto hi = static_cast<std::ptrdiff_t>(std::floor(cuts[s] * n));
    child.elements.insert(child.elements.end(), src.elements.begin() + lo,
                          src.elements.begin() + hi);
    start = cuts[s];
  }
  if (size_of(child) > p.max_elements) child.elements.resize(p.max_elements);
  if (size_of(child) < p.min_elements) return a;
  return child;
}

}  // namespace animat
