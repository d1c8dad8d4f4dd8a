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

// The indices `named` of [0, n) (others ignored) and k more drawn from the rest, ascending; with
// none named, draw_indices(k, n, rng).
std::vector<int> damaged_indices(std::span<const int> named, int k, int n, Rng& rng);

// The new indices of `indices` once the springs `removed` (ascending) are gone; a removed one is
// dropped.
std::vector<int> surviving_indices(std::span<const int> indices, std::span<const int> removed);

// Removes the springs `broken` (ascending) from an adult scene and their entries of `rest`
// (u, one per spring): the outline keeps the others, and a chamber with a broken wall is gone
// (it holds no pressure).
void break_springs(BodyScene& scene, std::vector<double>& rest, std::span<const int> broken);

}  // namespace animat
