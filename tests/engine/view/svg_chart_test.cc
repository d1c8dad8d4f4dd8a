#include "engine/view/svg_chart.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <regex>
#include <vector>

namespace animat {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

// Every element is closed in order, and text holds no bare '&': what an XML parser requires of
// this document (the chart writes no comments, CDATA or processing instructions).
bool well_formed(const std::string& svg) {
  std::vector<std::string> open;
  const std::regex tag(R"re(<(/?)([a-z]+)[^<>]*?(/?)>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), tag); it != std::sregex_iterator();
       ++it) {
    const std::smatch& m = *it;
    if (m[1] == "/") {
      if (open.empty() || open.back() != m[2]) return false;
      open.pop_back();
    } else if (m[3] != "/") {
      open.push_back(m[2]);
    }
  }
  return open.empty() && !std::regex_search(svg, std::regex("&(?!(amp|lt|gt|quot);)"));
}

// The number of x,y pairs over all polylines.
int polyline_points(const std::string& svg) {
  int n = 0;
  const std::regex line(R"re(<polyline points="([^"]*)")re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), line); it != std::sregex_iterator();
       ++it)
    n += count((*it)[1].str(), ",");
  return n;
}

void expect_nice_linear(double lo, double hi) {
  SCOPED_TRACE(testing::Message() << "[" << lo << ", " << hi << "]");
  const AxisTicks t = nice_ticks(lo, hi, false);
  ASSERT_GE(t.ticks.size(), 2u);
  EXPECT_LE(t.ticks.size(), 12u);
  EXPECT_LE(t.ticks.front(), lo);
  EXPECT_GE(t.ticks.back(), hi);
  EXPECT_LE(t.lo, lo);
  EXPECT_GE(t.hi, hi);
  const double step = t.ticks[1] - t.ticks[0];
  const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
  EXPECT_TRUE(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
              std::abs(mantissa - 5) < 1e-9)
      << step;
  for (std::size_t i = 1; i < t.ticks.size(); ++i) {
    EXPECT_NEAR(t.ticks[i] - t.ticks[i - 1], step, 1e-9 * step);
    EXPECT_NEAR(std::round(t.ticks[i] / step), t.ticks[i] / step, 1e-9);  // multiples of step
  }
}

TEST(NiceTicks, LinearStepsAreOneTwoOrFiveAndCoverTheRange) {
  expect_nice_linear(0, 1);
  expect_nice_linear(0.13, 0.87);
  expect_nice_linear(-3.2, 17.5);
  expect_nice_linear(1234, 98765);
  expect_nice_linear(-0.004, -0.001);
  expect_nice_linear(5, 5);  // one value still gets a range around it
  expect_nice_linear(0, 0);
}

TEST(NiceTicks, LinearTicksOfARoundRangeAreThatRange) {
  const AxisTicks t = nice_ticks(0, 10, false);
  EXPECT_EQ(t.ticks, (std::vector<double>{0, 2, 4, 6, 8, 10}));
  EXPECT_EQ(t.lo, 0);
  EXPECT_EQ(t.hi, 10);
}

TEST(NiceTicks, LogTicksAreWholeDecadesCoveringTheRange) {
  const AxisTicks t = nice_ticks(0.003, 450, true);
  EXPECT_EQ(t.ticks.size(), 7u);  // 1e-3 .. 1e3
  for (const double v : t.ticks) EXPECT_NEAR(std::log10(v), std::round(std::log10(v)), 1e-12);
  EXPECT_LE(t.lo, 0.003);
  EXPECT_GE(t.hi, 450);
  const AxisTicks one = nice_ticks(20, 30, true);
  EXPECT_EQ(one.ticks.size(), 2u);
  EXPECT_LE(one.lo, 20);
  EXPECT_GE(one.hi, 30);
  const AxisTicks wide = nice_ticks(1e-30, 1e30, true);
  EXPECT_LE(wide.ticks.size(), 11u);
  EXPECT_LE(wide.lo, 1e-30);
  EXPECT_GE(wide.hi, 1e30);
}

TEST(NiceTicks, NoDataGivesADefaultRange) {
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_GE(nice_ticks(inf, -inf, false).ticks.size(), 2u);
  EXPECT_GE(nice_ticks(inf, -inf, true).ticks.size(), 2u);
}

Chart two_series() {
  Chart c;
  c.title = "a & b <test>";
  c.x.label = "time";
  c.y.label = "value";
  c.series.push_back({.name = "alpha", .points = {{0, 1}, {1, 2}, {2, kNaN}, {3, 4}, {4, 5}}});
  c.series.push_back(
      {.name = "beta", .points = {{0, 3, "first"}, {4, -2, "last"}}, .markers = true});
  return c;
}

TEST(SvgChart, IsAStandaloneWellFormedDocument) {
  const std::string svg = chart_svg(two_series());
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  ASSERT_GE(svg.size(), 7u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_TRUE(well_formed(svg)) << svg;
  EXPECT_NE(svg.find("fill=\"white\""), std::string::npos);
  EXPECT_NE(svg.find("a &amp; b &lt;test&gt;"), std::string::npos);
  for (const char* s : {">alpha<", ">beta<", ">time<", ">value<"})
    EXPECT_NE(svg.find(s), std::string::npos) << s;
}

TEST(SvgChart, ANonFinitePointBreaksTheLine) {
  const std::string svg = chart_svg(two_series());
  EXPECT_EQ(count(svg, "<polyline"), 3);  // alpha in two pieces, beta in one
  EXPECT_EQ(polyline_points(svg), 4 + 2);
  EXPECT_EQ(svg.find("nan"), std::string::npos);
}

TEST(SvgChart, MarkersAndTooltips) {
  const std::string svg = chart_svg(two_series());
  EXPECT_EQ(count(svg, "<circle cx"), 2);  // beta's markers; alpha has none
  EXPECT_NE(svg.find("<title>first</title>"), std::string::npos);
  EXPECT_NE(svg.find("<title>last</title>"), std::string::npos);
}

TEST(SvgChart, LogAxisSkipsValuesThatHaveNoLogarithm) {
  Chart c;
  c.x.log = c.y.log = true;
  c.series.push_back({.name = "s", .points = {{1, 10}, {10, 0}, {100, 1000}, {-1, 5}}});
  const std::string svg = chart_svg(c);
  EXPECT_EQ(polyline_points(svg), 2);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_NE(svg.find(">1e3<"), std::string::npos);
  const AxisTicks y = chart_ticks(c, true);
  EXPECT_LE(y.lo, 10);
  EXPECT_GE(y.hi, 1000);
}

TEST(SvgChart, ReferenceLinesAreDrawnAndInsideTheRange) {
  Chart c = two_series();
  c.references.push_back({.value = 10, .vertical = true, .label = "limit"});
  c.references.push_back({.value = -7, .vertical = false, .label = "floor"});
  EXPECT_GE(chart_ticks(c, false).hi, 10);
  EXPECT_LE(chart_ticks(c, true).lo, -7);
  const std::string svg = chart_svg(c);
  EXPECT_EQ(count(svg, "stroke-dasharray"), 2);
  EXPECT_NE(svg.find(">limit<"), std::string::npos);
  EXPECT_TRUE(well_formed(svg));
}

TEST(SvgChart, ChartTicksCoverTheFinitePointsOnly) {
  const Chart c = two_series();
  const AxisTicks y = chart_ticks(c, true);
  EXPECT_LE(y.lo, -2);
  EXPECT_GE(y.hi, 5);
  EXPECT_LT(y.hi - y.lo, 20);
}

TEST(SvgChart, TextIsValidUtf8WithoutControlCharacters) {
  const std::string fffd = "\xEF\xBF\xBD";
  EXPECT_EQ(valid_utf8("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x90\x9F"),
            "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x90\x9F");                // kept as they are
  EXPECT_EQ(valid_utf8("caf\xE9"), "caf" + fffd);                        // Latin-1
  EXPECT_EQ(valid_utf8("\xC0\xAF"), fffd + fffd);                        // overlong '/'
  EXPECT_EQ(valid_utf8("\xED\xA0\x80"), fffd + fffd + fffd);             // a surrogate
  EXPECT_EQ(valid_utf8("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // above U+10FFFF
  EXPECT_EQ(valid_utf8("\xE2\x82"), fffd + fffd);                        // cut short
  EXPECT_EQ(xml_escaped("a\x01<\xFF>"), "a" + fffd + "&lt;" + fffd + "&gt;");
}

// Clones: every fitness within a few ulps. The ticks are few and finite (this once never ended).
TEST(NiceTicks, ASpanOfAFewUlpsGetsFewTicks) {
  double hi = 9.62832;
  for (int k = 0; k < 3; ++k) hi = std::nextafter(hi, 100.0);
  for (const auto& [lo, top] : {std::pair{9.62832, hi}, std::pair{-1e-300, 1e-300},
                                std::pair{-1e308, 1e308}, std::pair{0.0, 1e308}}) {
    const AxisTicks t = nice_ticks(lo, top, false);
    ASSERT_GE(t.ticks.size(), 2u);
    EXPECT_LE(t.ticks.size(), 102u);
    EXPECT_LE(t.lo, lo);
    EXPECT_GE(t.hi, top);
    for (const double v : t.ticks) EXPECT_TRUE(std::isfinite(v));
  }
}

}  // namespace
}  // namespace animat
