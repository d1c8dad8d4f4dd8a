// The shape of a grown body: its cells and chambers, its extent along and across its principal
// axis, and a class. A line (every cell on one axis, no chamber) can never turn: every spring
// force and actuation acts along the axis and the outline has no normal drag.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include "engine/config/experiment.h"
#include "engine/evaluation/components.h"
#include "engine/model/body_scene.h"
#include "genome/genome.h"

namespace animat {

enum class ShapeClass {
  kLine,       // no chamber, every cell centre on the principal axis
  kChain,      // no chamber, off the axis (a bent or branched chain)
  kChambered,  // at least one chamber: a two-dimensional body
};

std::string_view shape_class_name(ShapeClass c);

struct BodyShape {
  int cells = 0;
  int chambers = 0;
  double along = 0.0;   // u, extent of the cell centres along the principal axis
  double across = 0.0;  // u, across it
  ShapeClass kind = ShapeClass::kLine;
};

// u: cell centres closer than this to the principal axis are on it (far below a cell's size,
// far above rounding: a line turned by pi at division is off by about 1e-15 u).
constexpr double kOnAxis = 1e-6;

// The principal (major) axis of the cells' positions (a unit vector), oriented along (mx, my).
std::array<double, 2> principal_axis(const StateView& s, double mx = 1.0, double my = 0.0);

// The shape of `s` with `chambers` chambers.
BodyShape body_shape(const StateView& s, int chambers);

// The body `genome` grows under `e` (its scene start: a zygote's development, or the adult a
// scene names), as the evaluation grows it.
BodyShape grown_shape(const Genome& genome, const Experiment& e, const Components& c);

// "line: 12 cells, 0 chambers, 176 u along its principal axis, 0 u across (as grown)".
std::string shape_line(const BodyShape& shape);

}  // namespace animat
