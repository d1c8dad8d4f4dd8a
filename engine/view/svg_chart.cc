#include "engine/view/svg_chart.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

namespace animat {
namespace {

// px: room for the title above, the tick labels and axis label below and left, the legend right.
constexpr double kLeft = 80, kRight = 230, kTop = 40, kBottom = 60;
const char* const kPalette[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e",
                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

bool usable(double v, bool log) {
  return std::isfinite(v) && (!log || v > 0);
}

bool usable(const ChartPoint& p, const Chart& c) {
  return usable(p.x, c.x.log) && usable(p.y, c.y.log);
}

// The tick's text: whole decades as 1eN; linear ticks with the decimals their step needs.
std::string tick_label(double v, const AxisTicks& t, bool log) {
  if (log) return fmt::format("1e{:g}", std::round(std::log10(v)));
  const double step = t.ticks.size() > 1 ? t.ticks[1] - t.ticks[0] : 1.0;
  if (std::abs(v) >= 1e6 || step < 1e-6) return fmt::format("{:g}", v);
  const int decimals = step >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return fmt::format("{:.{}f}", v, decimals);
}

// Maps a value of an axis to a fraction of the plot's extent, 0 at lo and 1 at hi.
double fraction(double v, const AxisTicks& t, bool log) {
  if (log) return (std::log10(v) - std::log10(t.lo)) / (std::log10(t.hi) - std::log10(t.lo));
  // In halves: an axis from -1.7e308 to 1.7e308 spans more than a double holds.
  return (v / 2 - t.lo / 2) / (t.hi / 2 - t.lo / 2);
}

}  // namespace

std::string valid_utf8(std::string_view s) {
  std::string out;
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  for (std::size_t i = 0; i < s.size();) {
    const unsigned char c = byte(i);
    const std::size_t n = c < 0x80                 ? 1
                          : c >= 0xC2 && c <= 0xDF ? 2
                          : c >= 0xE0 && c <= 0xEF ? 3
                          : c >= 0xF0 && c <= 0xF4 ? 4
                                                   : 0;
    bool ok = n > 0 && i + n <= s.size();
    for (std::size_t k = 1; ok && k < n; ++k) ok = (byte(i + k) & 0xC0) == 0x80;
    if (ok && n >= 3) {  // no overlong forms, no surrogates, nothing above U+10FFFF
      const unsigned char c1 = byte(i + 1);
      ok = !(c == 0xE0 && c1 < 0xA0) && !(c == 0xED && c1 > 0x9F) && !(c == 0xF0 && c1 < 0x90) &&
           !(c == 0xF4 && c1 > 0x8F);
    }
    if (ok) {
      out.append(s.substr(i, n));
      i += n;
    } else {
      out += "\xEF\xBF\xBD";
      ++i;
    }
  }
  return out;
}

std::string xml_escaped(std::string_view text) {
  std::string out;
  for (const char c : valid_utf8(text)) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
      out += "\xEF\xBF\xBD";
      continue;
    }
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

AxisTicks nice_ticks(double lo, double hi, bool log) {
  AxisTicks t;
  if (log) {
    if (!(lo <= hi) || !(lo > 0)) lo = 1, hi = 10;
    double a = std::floor(std::log10(lo)), b = std::ceil(std::log10(hi));
    if (b == a) b += 1;
    // At most about ten labelled decades.
    const double k = std::max(1.0, std::ceil((b - a) / 10));
    a = std::floor(a / k) * k, b = std::ceil(b / k) * k;
    for (double d = a; d <= b; d += k) t.ticks.push_back(std::pow(10.0, d));
    t.lo = std::pow(10.0, a), t.hi = std::pow(10.0, b);
    return t;
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  // A span of a few ulps (clones' fitness) is drawn as one value: its steps would be too small
  // to count with.
  if (hi / 2 - lo / 2 <= 0.5e-9 * std::max(std::abs(lo), std::abs(hi))) {
    const double mid = lo / 2 + hi / 2;
    lo = hi = mid;
    const double pad = lo == 0 ? 1.0 : std::abs(lo) * 0.1;
    lo -= pad, hi += pad;
  }
  // About five intervals; the tolerance keeps a bound that is a multiple of the step a tick.
  const double raw = (hi / 2 - lo / 2) / 2.5,
               magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / magnitude;
  const double step = (f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10) * magnitude;
  const double first = std::floor(lo / step + 1e-9), last = std::ceil(hi / step - 1e-9);
  if (!std::isfinite(step) || !(last - first >= 0 && last - first <= 100) ||
      !std::isfinite(first * step) || !std::isfinite(last * step)) {  // its two ends
    t.ticks = {lo, hi};
    t.lo = lo, t.hi = hi;
    return t;
  }
  for (double i = first; i <= last; ++i) t.ticks.push_back(i * step);
  t.lo = std::min(lo, t.ticks.front()), t.hi = std::max(hi, t.ticks.back());
  return t;
}

AxisTicks chart_ticks(const Chart& c, bool y_axis) {
  const bool log = y_axis ? c.y.log : c.x.log;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  const auto take = [&](double v) { lo = std::min(lo, v), hi = std::max(hi, v); };
  for (const ChartSeries& s : c.series) {
    for (const ChartPoint& p : s.points)
      if (usable(p, c)) take(y_axis ? p.y : p.x);
    if (!y_axis || s.band_lo.size() != s.points.size() || s.band_hi.size() != s.points.size())
      continue;
    for (std::size_t i = 0; i < s.points.size(); ++i)
      for (const double v : {s.band_lo[i], s.band_hi[i]})
        if (usable(ChartPoint{s.points[i].x, v}, c)) take(v);
  }
  for (const ChartReference& r : c.references)
    if (r.vertical != y_axis && usable(r.value, log)) take(r.value);
  return nice_ticks(lo, hi, log);
}

std::string chart_svg(const Chart& c) {
  const double W = c.width, H = c.height, right = W - kRight, bottom = H - kBottom;
  const AxisTicks xt = chart_ticks(c, false), yt = chart_ticks(c, true);
  const auto px = [&](double x) { return kLeft + fraction(x, xt, c.x.log) * (right - kLeft); };
  const auto py = [&](double y) { return bottom - fraction(y, yt, c.y.log) * (bottom - kTop); };
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{}\" height=\"{}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"100%\" height=\"100%\" "
      "fill=\"white\"/>\n<text x=\"{}\" y=\"22\" font-size=\"14\">{}</text>\n",
      W, H, kLeft, xml_escaped(c.title));
  for (const double v : xt.ticks)
    out += fmt::format(
        "<line x1=\"{0:.1f}\" y1=\"{1}\" x2=\"{0:.1f}\" y2=\"{2}\" stroke=\"#ddd\"/>"
        "<text x=\"{0:.1f}\" y=\"{3}\" text-anchor=\"middle\">{4}</text>\n",
        px(v), kTop, bottom, bottom + 18, tick_label(v, xt, c.x.log));
  for (const double v : yt.ticks)
    out += fmt::format(
        "<line x1=\"{0}\" y1=\"{1:.1f}\" x2=\"{2}\" y2=\"{1:.1f}\" stroke=\"#ddd\"/>"
        "<text x=\"{3}\" y=\"{4:.1f}\" text-anchor=\"end\">{5}</text>\n",
        kLeft, py(v), right, kLeft - 6, py(v) + 4, tick_label(v, yt, c.y.log));
  out += fmt::format(
      "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n<text x=\"20\" y=\"{}\" "
      "transform=\"rotate(-90 20 {})\" text-anchor=\"middle\">{}</text>\n",
      (kLeft + right) / 2, H - 16, xml_escaped(c.x.label), (kTop + bottom) / 2, (kTop + bottom) / 2,
      xml_escaped(c.y.label));
  for (const ChartReference& r : c.references) {
    if (!usable(r.value, r.vertical ? c.x.log : c.y.log)) continue;
    const double x1 = r.vertical ? px(r.value) : kLeft, x2 = r.vertical ? x1 : right;
    const double y1 = r.vertical ? kTop : py(r.value), y2 = r.vertical ? bottom : y1;
    out += fmt::format(
        "<line x1=\"{:.1f}\" y1=\"{:.1f}\" x2=\"{:.1f}\" y2=\"{:.1f}\" stroke=\"{}\" "
        "stroke-dasharray=\"4 3\"/><text x=\"{:.1f}\" y=\"{:.1f}\" fill=\"{}\" "
        "text-anchor=\"{}\">{}</text>\n",
        x1, y1, x2, y2, r.color, r.vertical ? x1 + 4 : x2 - 4, r.vertical ? y1 + 12 : y1 - 4,
        r.color, r.vertical ? "start" : "end", xml_escaped(r.label));
  }
  for (std::size_t k = 0; k < c.series.size(); ++k) {
    const ChartSeries& s = c.series[k];
    const std::string color = s.color.empty() ? kPalette[k % std::size(kPalette)] : s.color;
    if (s.band_lo.size() == s.points.size() && s.band_hi.size() == s.points.size()) {
      // One polygon per run of usable band values, below the lines.
      std::string upper, lower;
      const auto close = [&] {
        if (!upper.empty())
          out += fmt::format("<polygon points=\"{}{}\" fill=\"{}\" fill-opacity=\"0.18\"/>\n",
                             upper, lower, color);
        upper.clear();
        lower.clear();
      };
      for (std::size_t i = 0; i < s.points.size(); ++i) {
        const ChartPoint lo{s.points[i].x, s.band_lo[i]}, hi{s.points[i].x, s.band_hi[i]};
        if (!usable(lo, c) || !usable(hi, c)) {
          close();
          continue;
        }
        upper += fmt::format("{:.1f},{:.1f} ", px(hi.x), py(hi.y));
        lower = fmt::format("{:.1f},{:.1f} ", px(lo.x), py(lo.y)) + lower;
      }
      close();
    }
    // One polyline per run of usable points: a non-finite point breaks the line.
    std::string pts, marks;
    const auto flush = [&] {
      if (s.line && !pts.empty())
        out += fmt::format("<polyline points=\"{}\" fill=\"none\" stroke=\"{}\"/>\n", pts, color);
      pts.clear();
    };
    for (const ChartPoint& p : s.points) {
      if (!usable(p, c)) {
        flush();
        continue;
      }
      pts += fmt::format("{:.1f},{:.1f} ", px(p.x), py(p.y));
      // A tooltip without a visible marker still needs something to hover over.
      if (s.markers || !p.tooltip.empty())
        marks += fmt::format("<circle cx=\"{:.1f}\" cy=\"{:.1f}\" r=\"3.5\" fill=\"{}\"{}>",
                             px(p.x), py(p.y), color, s.markers ? "" : " fill-opacity=\"0\"") +
                 (p.tooltip.empty() ? "" : "<title>" + xml_escaped(p.tooltip) + "</title>") +
                 "</circle>\n";
    }
    flush();
    out += marks;
    const double ly = kTop + 20 * k;
    out += (s.line ? fmt::format("<rect x=\"{}\" y=\"{}\" width=\"14\" height=\"3\" fill=\"{}\"/>",
                                 right + 16, ly + 8, color)
                   : fmt::format("<circle cx=\"{}\" cy=\"{}\" r=\"3.5\" fill=\"{}\"/>", right + 23,
                                 ly + 9.5, color)) +
           fmt::format("<text x=\"{}\" y=\"{}\">{}</text>\n", right + 36, ly + 13,
                       xml_escaped(s.name));
  }
  return out + "</svg>\n";
}

}  // namespace animat
