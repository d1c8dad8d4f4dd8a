#include "engine/view/trajectory_svg.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "engine/view/svg_chart.h"

namespace animat {
namespace {

constexpr double kTop = 40;  // px above each panel, for its caption

const AssayRun& run_of(const TrajectoryRun& r) {
  const AssayPlacement& pl = r.assay->placements.at(static_cast<std::size_t>(r.placement));
  return r.signal ? pl.signal : pl.blind;
}

// The box a panel must show (u): start, path, end and particle, with a margin.
struct Box {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  void add(double x, double y, double r = 0) {
    x0 = std::min(x0, x - r), y0 = std::min(y0, y - r);
    x1 = std::max(x1, x + r), y1 = std::max(y1, y + r);
  }
  double span() const { return std::max(x1 - x0, y1 - y0); }
};

Box box_of(const TrajectoryRun& r) {
  const Assay& a = *r.assay;
  const AssayRun& run = run_of(r);
  Box b;
  for (std::size_t i = 0; i < a.start_x.size(); ++i)
    b.add(a.start_x[i], a.start_y[i], a.cell_radius);
  for (const auto& q : run.path_points) b.add(q[0], q[1]);
  for (std::size_t i = 0; i < run.end_x.size(); ++i)
    b.add(run.end_x[i], run.end_y[i], a.cell_radius);
  const auto& food = a.foods.at(static_cast<std::size_t>(r.placement));
  b.add(food[0], food[1], a.food_radius);
  return b;
}

// A round length near a quarter of the panel: 1, 2 or 5 times a power of ten.
double scale_bar_length(double span_u) {
  const double target = span_u / 4;
  const double p = std::pow(10.0, std::floor(std::log10(target)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= target) return m * p;
  return p;
}

std::string panel(const TrajectoryRun& r, double left, double size, double scale) {
  const Assay& a = *r.assay;
  const AssayRun& run = run_of(r);
  const AssayPlacement& pl = a.placements.at(static_cast<std::size_t>(r.placement));
  const Box b = box_of(r);
  const double cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2, top = kTop;
  const auto X = [&](double x) { return left + size / 2 + (x - cx) * scale; };
  const auto Y = [&](double y) { return top + size / 2 - (y - cy) * scale; };
  std::string g = fmt::format(
      "<g><rect x='{:.1f}' y='{:.1f}' width='{:.1f}' height='{:.1f}' "
      "fill='#fcfcfc' stroke='#ccc'/>\n",
      left, top, size, size);
  g += fmt::format(
      "<clipPath id='clip{0:.0f}'><rect x='{0:.1f}' y='{1:.1f}' width='{2:.1f}' "
      "height='{2:.1f}'/></clipPath><g clip-path='url(#clip{0:.0f})'>\n",
      left, top, size);
  const auto& food = a.foods.at(static_cast<std::size_t>(r.placement));
  // The signal's reach: c_food falls to 0 at food.range from the particle.
  g += fmt::format(
      "<circle cx='{:.1f}' cy='{:.1f}' r='{:.1f}' fill='#fff4d6' stroke='#e0b040' "
      "stroke-dasharray='6 4'/>\n",
      X(food[0]), Y(food[1]), a.food_range * scale);
  g += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='{:.1f}' fill='#d08000'/>\n", X(food[0]),
                   Y(food[1]), std::max(2.0, a.food_radius * scale));
  for (std::size_t i = 0; i < a.start_x.size(); ++i)
    g += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='{:.1f}' fill='#9ab' opacity='0.7'/>\n",
                     X(a.start_x[i]), Y(a.start_y[i]), a.cell_radius * scale);
  for (std::size_t i = 0; i < run.end_x.size(); ++i)
    g += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='{:.1f}' fill='#2a6' opacity='0.7'/>\n",
                     X(run.end_x[i]), Y(run.end_y[i]), a.cell_radius * scale);
  std::string points;
  const std::size_t n = run.path_points.size(), stride = std::max<std::size_t>(1, n / 2000);
  for (std::size_t k = 0; k < n; k += stride)
    points += fmt::format("{:.1f},{:.1f} ", X(run.path_points[k][0]), Y(run.path_points[k][1]));
  if (n > 0)
    points +=
        fmt::format("{:.1f},{:.1f}", X(run.path_points[n - 1][0]), Y(run.path_points[n - 1][1]));
  g +=
      fmt::format("<polyline points='{}' fill='none' stroke='#135' stroke-width='1.5'/>\n", points);
  if (n > 0) {  // the heading at placement, one body length long
    const double sx = run.path_points[0][0], sy = run.path_points[0][1];
    const double ex = sx + a.start_heading[0] * a.body_length,
                 ey = sy + a.start_heading[1] * a.body_length;
    g += fmt::format(
        "<line x1='{:.1f}' y1='{:.1f}' x2='{:.1f}' y2='{:.1f}' stroke='#c22' "
        "stroke-width='2' marker-end='url(#arrow)'/>\n",
        X(sx), Y(sy), X(ex), Y(ey));
    g += fmt::format("<circle cx='{:.1f}' cy='{:.1f}' r='3' fill='#c22'/>\n", X(sx), Y(sy));
  }
  g += "</g>\n";
  const double bar = scale_bar_length(size / scale);
  g += fmt::format(
      "<line x1='{0:.1f}' y1='{1:.1f}' x2='{2:.1f}' y2='{1:.1f}' stroke='#000' "
      "stroke-width='3'/><text x='{0:.1f}' y='{3:.1f}' font-size='12'>{4:g} u</text>\n",
      left + 12, top + size - 12, left + 12 + bar * scale, top + size - 18, bar);
  const std::string where =
      fmt::format("{}, {:.0f} deg, {:.0f} u ({:.1f} body lengths)", pl.side > 0 ? "left" : "right",
                  pl.angle_deg, pl.distance, pl.distance / a.body_length);
  const std::string outcome =
      fmt::format("{}: {}, turn {:.0f} deg", r.signal ? "with the signal" : "blind",
                  run.reached ? fmt::format("reached at step {}", run.steps)
                              : fmt::format("not reached, {:.0f} u away", run.final_distance),
                  run.turn_deg);
  g += fmt::format(
      "<text x='{0:.1f}' y='{1:.1f}' font-size='12'>{2}</text><text x='{0:.1f}' "
      "y='{3:.1f}' font-size='12'>{4}</text>\n",
      left + 4, top - 22, xml_escaped(where), top - 7, xml_escaped(outcome));
  return g + "</g>\n";
}

}  // namespace

std::string trajectory_svg(std::span<const TrajectoryRun> runs, double size,
                           const std::string& title) {
  double span = 1.0;
  for (const TrajectoryRun& r : runs) {
    if (run_of(r).path_points.empty())
      throw std::invalid_argument(
          fmt::format("trajectory_svg: placement {} kept no path", r.placement));
    span = std::max(span, box_of(r).span());
  }
  const double scale = 0.9 * size / span, gap = 16;
  const double width = runs.size() * (size + gap) + gap, height = size + kTop + 32;
  std::string out = fmt::format(
      "<svg xmlns='http://www.w3.org/2000/svg' width='{:.0f}' height='{:.0f}' "
      "font-family='sans-serif'>\n<defs><marker id='arrow' viewBox='0 0 10 10' refX='8' "
      "refY='5' markerWidth='6' markerHeight='6' orient='auto-start-reverse'><path d='M 0 0 L "
      "10 5 L 0 10 z' fill='#c22'/></marker></defs>\n<rect width='100%' height='100%' "
      "fill='white'/>\n",
      width, height);
  for (std::size_t k = 0; k < runs.size(); ++k)
    out += panel(runs[k], gap + k * (size + gap), size, scale);
  out += fmt::format(
      "<text x='{:.0f}' y='{:.0f}' font-size='11' fill='#444'>{}grey: cells at placement; "
      "green: at the end; red: heading at placement; line: centre-of-mass path; dashed: "
      "where the signal reaches</text>\n",
      gap, height - 12, title.empty() ? "" : xml_escaped(title) + ". ");
  return out + "</svg>\n";
}

}  // namespace animat
