// Figure-style body pictures: the colour scales of the paper's figures, one circle per cell, a
// line per spring, and text that cannot break the document.
#include "engine/view/body_svg.h"

#include <gtest/gtest.h>

namespace animat {
namespace {

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

TEST(BodySvg, ActivationAndChangeColoursFollowThePapersScales) {
  EXPECT_EQ(activation_color(0.0), "#33bf33");              // green: at rest
  EXPECT_EQ(activation_color(1.0), "#ff261a");              // red: expansion
  EXPECT_EQ(activation_color(-1.0), "#264dff");             // blue: contraction
  EXPECT_EQ(activation_color(5.0), activation_color(1.0));  // clamped
  EXPECT_EQ(change_color(0.0, 0.3), "#ffffff");             // white: no change
  EXPECT_EQ(change_color(0.3, 0.3), "#ff190d");
  EXPECT_EQ(change_color(-0.6, 0.3), "#1940ff");
  EXPECT_EQ(change_color(0.1, 0.0), "#ffffff");  // no scale: nothing changed anywhere
}

TEST(BodySvg, DrawsEveryCellAndSpringAndEscapesText) {
  const std::vector<float> x{0, 16, 8}, y{0, 0, 14};
  ReplayTopology t;
  t.springs = {0, 1, 1, 2, 2, 0};
  t.outline = {0, 1, 2};
  t.chambers = {{0, 1, 2}};
  BodyPicture b;
  b.x = x;
  b.y = y;
  b.topology = &t;
  b.fill = {"#ff0000", "#00ff00", "#0000ff"};
  b.cell_radius = 8;
  b.food = FoodParticle{100, 0};
  b.food_radius = 8;
  b.label = "a <b> & c";
  b.up = std::pair(1.0, 0.0);
  const std::vector<BodyPicture> two{b, b};
  const std::string svg = body_svg(two, 200, 200, "title & <more>");
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"400\"", 0), 0u);
  EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
  EXPECT_EQ(count(svg, "<circle"), 2 * (3 + 1));  // cells and the food particle
  EXPECT_EQ(count(svg, "<line"), 2 * 3);
  EXPECT_EQ(count(svg, "<polygon"), 2);
  EXPECT_EQ(count(svg, "fill=\"#0000ff\""), 2);
  EXPECT_NE(svg.find("a &lt;b&gt; &amp; c"), std::string::npos);
  EXPECT_NE(svg.find("title &amp; &lt;more&gt;"), std::string::npos);
  EXPECT_EQ(svg.find("<b>"), std::string::npos);
}

TEST(BodySvg, PicturesSideBySideShareOneScale) {
  const std::vector<float> x1{0}, y1{0}, x3{0, 40, 80}, y3{0, 0, 0};
  BodyPicture one, three;
  one.x = x1, one.y = y1, three.x = x3, three.y = y3;
  one.cell_radius = three.cell_radius = 8;
  const std::vector<BodyPicture> both{one, three};
  const std::string svg = body_svg(both, 200, 200);
  std::vector<std::string> radii;
  for (std::size_t at = svg.find(" r=\""); at != std::string::npos; at = svg.find(" r=\"", at + 1))
    radii.push_back(svg.substr(at, svg.find('"', at + 4) - at));
  ASSERT_EQ(radii.size(), 4u);
  for (const std::string& r : radii) EXPECT_EQ(r, radii.back());  // the 3-cell body sets it
  EXPECT_NE(body_svg(std::span(&one, 1), 200, 200).find(" r=\"92.0\""), std::string::npos);
}

TEST(BodySvg, TurnsTheMainAxisUp) {
  // Two cells along +x; with `up` = +x the second is drawn straight above the first.
  const std::vector<float> x{0, 20}, y{0, 0};
  BodyPicture b;
  b.x = x;
  b.y = y;
  b.fill = {"#111111", "#222222"};
  b.up = std::pair(1.0, 0.0);
  const std::string svg = body_svg_group(b, 0, 0, 100, 100);
  const auto centre = [&](const std::string& fill) {
    const std::size_t at = svg.rfind("<circle", svg.find("fill=\"" + fill));
    double cx = 0, cy = 0;
    std::sscanf(svg.c_str() + at, "<circle cx=\"%lf\" cy=\"%lf\"", &cx, &cy);
    return std::pair(cx, cy);
  };
  const auto [ax, ay] = centre("#111111");
  const auto [bx, by] = centre("#222222");
  EXPECT_NEAR(ax, bx, 0.11);
  EXPECT_LT(by, ay - 10);  // SVG y grows downward: above means smaller
}

}  // namespace
}  // namespace animat
