#include "engine/evaluation/body_shape.h"

#include <cmath>

#include <fmt/format.h>

#include "engine/body/body_simulation.h"
#include "engine/evaluation/experiment_scene.h"
#include "engine/model/ordered_sum.h"

namespace animat {

std::string_view shape_class_name(ShapeClass c) {
  switch (c) {
    case ShapeClass::kLine:
      return "line";
    case ShapeClass::kChain:
      return "chain";
    case ShapeClass::kChambered:
      return "chambered";
  }
  return "?";
}

std::array<double, 2> principal_axis(const StateView& s, double mx, double my) {
  const double cx = ordered_mean(s.x), cy = ordered_mean(s.y);
  const double sxx = ordered_mean((s.x - cx).square()), syy = ordered_mean((s.y - cy).square());
  const double sxy = ordered_mean(((s.x - cx) * (s.y - cy)));
  const double a = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
  std::array<double, 2> axis{std::cos(a), std::sin(a)};
  if (axis[0] * mx + axis[1] * my < 0) axis = {-axis[0], -axis[1]};
  return axis;
}

BodyShape body_shape(const StateView& s, int chambers) {
  BodyShape out;
  out.cells = static_cast<int>(s.x.size());
  out.chambers = chambers;
  if (out.cells == 0) return out;
  const auto [ax, ay] = principal_axis(s);
  const Eigen::ArrayXd along = s.x * ax + s.y * ay, across = s.y * ax - s.x * ay;
  out.along = along.maxCoeff() - along.minCoeff();
  out.across = across.maxCoeff() - across.minCoeff();
  out.kind = chambers > 0            ? ShapeClass::kChambered
             : out.across <= kOnAxis ? ShapeClass::kLine
                                     : ShapeClass::kChain;
  return out;
}

BodyShape grown_shape(const Genome& genome, const Experiment& e, const Components& c) {
  BodySimulation sim(e.model, c.backend(e.backend, e), c.controller(e.scene.controller, e, genome));
  grow_body(sim, e);
  return body_shape(sim.state(), sim.scene().num_chambers());
}

std::string shape_line(const BodyShape& shape) {
  return fmt::format(
      "{}: {} cells, {} chambers, {:.4g} u along its principal axis, {:.4g} u "
      "across (as grown)",
      shape_class_name(shape.kind), shape.cells, shape.chambers, shape.along, shape.across);
}

}  // namespace animat
