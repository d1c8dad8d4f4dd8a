// Damage done to an adult body (perturbation.broken_springs, frozen_springs, dead_cells): which
// springs and cells, drawn from a seed, and the scene without the broken springs.
#pragma once

#include <span>
#include <vector>

#include "base/rng.h"
#include "engine/model/body_scene.h"

namespace animat {

// k distinct indices of [0, n) (all of them when k >= n), ascending; a partial Fisher-Yates
// shuffle, so the first draws stay the same as k grows.
std::vector<int> draw_indices(int k, int n, Rng& rng);

// Removes the springs `broken` (ascending) from an adult scene and their entries of `rest`
// (u, one per spring): the outline keeps the others, and a chamber with a broken wall is gone
// (it holds no pressure).
void break_springs(BodyScene& scene, std::vector<double>& rest, std::span<const int> broken);

}  // namespace animat
