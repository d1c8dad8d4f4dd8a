#include "engine/view/body_svg.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "engine/view/svg_chart.h"

namespace animat {
namespace {

struct Rgb {
  double r, g, b;
};

std::string hex(Rgb c) {
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

Rgb mix(Rgb a, Rgb b, double t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

// Maps model coordinates into the picture: turned, centred on the bounding box, scaled to fit.
struct View {
  double cos = 1, sin = 0, cx = 0, cy = 0, scale = 1, left = 0, top = 0, width = 0, height = 0;

  std::pair<double, double> turn(double x, double y) const {
    return {cos * x - sin * y, sin * x + cos * y};
  }
  std::pair<double, double> at(double x, double y) const {
    const auto [tx, ty] = turn(x, y);
    return {left + width / 2 + (tx - cx) * scale, top + height / 2 - (ty - cy) * scale};
  }
};

View view_of(const BodyPicture& b, double left, double top, double width, double height) {
  View v{.left = left, .top = top, .width = width, .height = height};
  if (b.up) {  // rotate the `up` direction onto +y
    const double angle = std::atan2(b.up->first, b.up->second);
    v.cos = std::cos(angle);
    v.sin = std::sin(angle);
  }
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const auto extend = [&](double x, double y, double r) {
    const auto [tx, ty] = v.turn(x, y);
    x0 = std::min(x0, tx - r), x1 = std::max(x1, tx + r);
    y0 = std::min(y0, ty - r), y1 = std::max(y1, ty + r);
  };
  for (std::size_t i = 0; i < b.x.size(); ++i) extend(b.x[i], b.y[i], b.cell_radius);
  for (const auto& [x, y] : b.trail) extend(x, y, 0);
  if (b.food) extend(b.food->x, b.food->y, b.food_radius);
  if (x0 > x1) x0 = -1, x1 = 1, y0 = -1, y1 = 1;
  v.cx = (x0 + x1) / 2;
  v.cy = (y0 + y1) / 2;
  const double label = b.label.empty() ? 0 : 18;  // px kept for the label line
  v.scale = std::min((width - 16) / std::max(x1 - x0, 1e-9),
                     (height - 16 - label) / std::max(y1 - y0, 1e-9));
  v.top += label / 2;
  return v;
}

}  // namespace

std::string activation_color(double a) {
  const Rgb blue{0.15, 0.3, 1.0}, green{0.2, 0.75, 0.2}, red{1.0, 0.15, 0.1};
  a = std::clamp(a, -1.0, 1.0);
  return hex(a >= 0 ? mix(green, red, a) : mix(green, blue, -a));
}

std::string change_color(double d, double scale) {
  const Rgb white{1, 1, 1}, blue{0.1, 0.25, 1.0}, red{1.0, 0.1, 0.05};
  const double t = scale > 0 ? std::clamp(d / scale, -1.0, 1.0) : 0.0;
  return hex(t >= 0 ? mix(white, red, t) : mix(white, blue, -t));
}

std::string body_svg_group(const BodyPicture& b, double left, double top, double width,
                           double height, double scale) {
  View v = view_of(b, left, top, width, height);
  if (scale > 0) v.scale = scale;
  std::string out = "<g>\n";
  if (b.topology) {
    for (const std::vector<int>& chamber : b.topology->chambers) {
      std::string pts;
      for (const int i : chamber) {
        const auto [px, py] = v.at(b.x[i], b.y[i]);
        pts += fmt::format("{:.1f},{:.1f} ", px, py);
      }
      out += fmt::format("<polygon points=\"{}\" fill=\"#dde6f0\" stroke=\"none\"/>\n", pts);
    }
    const std::vector<int>& s = b.topology->springs;
    std::vector<bool> outer(s.size() / 2, false);
    for (const int k : b.topology->outline) outer[k] = true;
    for (std::size_t k = 0; k < outer.size(); ++k) {
      const auto [ax, ay] = v.at(b.x[s[2 * k]], b.y[s[2 * k]]);
      const auto [bx, by] = v.at(b.x[s[2 * k + 1]], b.y[s[2 * k + 1]]);
      out += fmt::format(
          "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
          "stroke-width=\"{}\"/>\n",
          ax, ay, bx, by, outer[k] ? "#333" : "#999", outer[k] ? 1.6 : 0.8);
    }
  }
  if (b.trail.size() > 1) {
    std::string pts;
    for (const auto& [x, y] : b.trail) {
      const auto [px, py] = v.at(x, y);
      pts += fmt::format("{:.1f},{:.1f} ", px, py);
    }
    out += fmt::format(
        "<polyline points=\"{}\" fill=\"none\" stroke=\"#888\" stroke-dasharray=\"3 2\"/>\n", pts);
  }
  for (std::size_t i = 0; i < b.x.size(); ++i) {
    const auto [px, py] = v.at(b.x[i], b.y[i]);
    out += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"{}\" stroke=\"#222\" "
        "stroke-width=\"0.6\"><title>cell {}</title></circle>\n",
        px, py, b.cell_radius * v.scale, i < b.fill.size() ? b.fill[i] : "#ccc", i);
  }
  if (b.food) {
    const auto [px, py] = v.at(b.food->x, b.food->y);
    out += fmt::format(
        "<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"{:.1f}\" fill=\"#f0a000\" stroke=\"#a06000\"/>\n",
        px, py, std::max(2.0, b.food_radius * v.scale));
  }
  if (!b.label.empty())
    out += fmt::format("<text x=\"{:.1f}\" y=\"{:.1f}\" text-anchor=\"middle\">{}</text>\n",
                       left + width / 2, top + 14, xml_escaped(b.label));
  return out + "</g>\n";
}

std::string body_svg(std::span<const BodyPicture> pictures, double width, double height,
                     const std::string& title) {
  const double head = title.empty() ? 0 : 24;
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{:.0f}\" height=\"{:.0f}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n",
      width * static_cast<double>(pictures.size()), height + head);
  if (!title.empty())
    out += fmt::format("<text x=\"8\" y=\"17\" font-size=\"14\">{}</text>\n", xml_escaped(title));
  double scale = 1e300;
  for (const BodyPicture& b : pictures)
    scale = std::min(scale, view_of(b, 0, 0, width, height).scale);
  for (std::size_t k = 0; k < pictures.size(); ++k)
    out += body_svg_group(pictures[k], width * static_cast<double>(k), head, width, height, scale);
  return out + "</svg>\n";
}

}  // namespace animat
