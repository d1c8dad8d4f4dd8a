// Adult bodies given by explicit cell positions rather than grown: for physics tests,
// cross-validation and benchmarks.
#pragma once

#include <span>

#include "engine/model/body_scene.h"

namespace animat {

// Rows of cells along +x, hexagonally spaced (`spacing` u between neighbours in a row,
// spacing * sqrt(3) / 2 between rows), each row centred on the x axis, so the body is
// mirror-symmetric about it. Counts {5, 5, 4, 3, 2, 1} make a body blunt at -x and pointed
// at +x. Velocities are zero.
BodyState rows_body(std::span<const int> row_counts, double spacing);

// u: the largest distance between two cells (0 for fewer than two).
double body_diameter(const StateView& s);

}  // namespace animat
