// A small 2-D line/scatter chart written as a standalone SVG document. The project's plots (the
// work-precision study, fitness over generations) are drawn through it, so that their axes, ticks
// and legends look alike and are tested once.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace animat {

struct ChartPoint {
  double x = 0.0, y = 0.0;
  std::string tooltip{};  // shown on hover (`<title>`); empty: none
};

struct ChartSeries {
  std::string name{};   // in the legend
  std::string color{};  // any SVG colour; empty: the next of the palette
  std::vector<ChartPoint> points{};
  bool line = true;
  bool markers = false;
  // A shaded band from band_lo to band_hi at each point's x (both empty, or one per point).
  std::vector<double> band_lo{}, band_hi{};
};

struct ChartAxis {
  std::string label{};
  bool log = false;  // log10; values <= 0 then count as non-finite
};

// A dashed line across the plot at x = value (vertical) or y = value.
struct ChartReference {
  double value = 0.0;
  bool vertical = true;
  std::string label{};
  std::string color = "#888";
};

struct Chart {
  std::string title{};
  ChartAxis x{}, y{};
  std::vector<ChartSeries> series{};
  std::vector<ChartReference> references{};
  double width = 760, height = 500;  // px, legend included
};

// The range an axis is drawn over and its tick values: linear steps of 1, 2 or 5 times a power
// of ten, or whole decades on a log axis; the first and last tick enclose [lo, hi].
struct AxisTicks {
  double lo = 0.0, hi = 1.0;  // the drawn range (on a log axis: the values, not their logs)
  std::vector<double> ticks;
};
AxisTicks nice_ticks(double lo, double hi, bool log);

// The ticks the chart is drawn with: over its finite points and its reference lines.
AxisTicks chart_ticks(const Chart& c, bool y_axis);

// Text for SVG/XML content and attributes: & < > " escaped, and what XML cannot hold (invalid
// UTF-8, control characters) replaced by U+FFFD.
std::string xml_escaped(std::string_view s);
// The text with every byte that is not part of valid UTF-8 replaced by U+FFFD.
std::string valid_utf8(std::string_view s);

// The whole SVG document, ending with "</svg>\n". A non-finite point leaves a gap in its line.
std::string chart_svg(const Chart& c);

}  // namespace animat
