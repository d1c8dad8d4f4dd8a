#include "engine/body/body_damage.h"

#include <algorithm>
#include <numeric>

namespace animat {

namespace {

// The first k of a seeded shuffle of [0, n), in the order drawn.
std::vector<int> shuffled(int k, int n, Rng& rng) {
  std::vector<int> all(std::max(n, 0));
  std::iota(all.begin(), all.end(), 0);
  k = std::clamp(k, 0, n);
  for (int i = 0; i < k; ++i)
    std::swap(all[i], all[static_cast<std::size_t>(rng.uniform_int(i, n - 1))]);
  all.resize(k);
  return all;
}

}  // namespace

std::vector<int> draw_indices(int k, int n, Rng& rng) {
  std::vector<int> out = shuffled(k, n, rng);
  std::ranges::sort(out);
  return out;
}

std::vector<int> damaged_indices(std::span<const int> named, int k, int n, Rng& rng) {
  std::vector<char> taken(std::max(n, 0), 0);
  std::vector<int> out;
  for (int i : named)
    if (i >= 0 && i < n && !taken[i]) taken[i] = 1, out.push_back(i);
  // Drawn in the order of draw_indices, skipping the named: the same draws with none named.
  const int drawn = std::clamp(k, 0, n - static_cast<int>(out.size()));
  const std::vector<int> order = shuffled(drawn + static_cast<int>(out.size()), n, rng);
  for (std::size_t j = 0, added = 0; j < order.size() && added < std::size_t(drawn); ++j)
    if (!taken[order[j]]) taken[order[j]] = 1, out.push_back(order[j]), ++added;
  std::ranges::sort(out);
  return out;
}

std::vector<int> surviving_indices(std::span<const int> indices, std::span<const int> removed) {
  std::vector<int> out;
  for (int i : indices) {
    if (std::ranges::binary_search(removed, i)) continue;
    out.push_back(i - static_cast<int>(std::ranges::lower_bound(removed, i) - removed.begin()));
  }
  return out;
}

void break_springs(BodyScene& scene, std::vector<double>& rest, std::span<const int> broken) {
  const int ns = scene.num_springs();
  std::vector<int> moved_to(ns, 0);  // the spring's new index, -1 where it broke
  for (int e : broken) moved_to[e] = -1;
  int kept = 0;
  for (int e = 0; e < ns; ++e) {
    if (moved_to[e] < 0) continue;
    moved_to[e] = kept;
    scene.springs[kept] = scene.springs[e];
    scene.rest0[kept] = scene.rest0[e];
    rest[kept] = rest[e];
    ++kept;
  }
  scene.springs.resize(kept);
  scene.rest0.resize(kept);
  rest.resize(kept);
  std::size_t out = 0;
  for (int e : scene.outline)
    if (moved_to[e] >= 0) scene.outline[out++] = moved_to[e];
  scene.outline.resize(out);
  std::vector<int> start{0}, cells, edges;
  std::vector<double> area0;
  for (int c = 0; c < scene.num_chambers(); ++c) {
    const int b = scene.chamber_start[c], end = scene.chamber_start[c + 1];
    if (std::any_of(scene.chamber_edges.begin() + b, scene.chamber_edges.begin() + end,
                    [&](int e) { return moved_to[e] < 0; }))
      continue;
    for (int k = b; k < end; ++k) {
      cells.push_back(scene.chamber_cells[k]);
      edges.push_back(moved_to[scene.chamber_edges[k]]);
    }
    start.push_back(static_cast<int>(cells.size()));
    area0.push_back(scene.chamber_area0[c]);
  }
  scene.chamber_start = std::move(start);
  scene.chamber_cells = std::move(cells);
  scene.chamber_edges = std::move(edges);
  scene.chamber_area0 = std::move(area0);
}

}  // namespace animat
