// SPDX-License-Identifier: GPL-3.0-or-later
// The SVG reader: shapes, path commands, transforms and viewBox against hand-computed
// coordinates; orientation of basic shapes by nesting parity; security refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::expect_error;

namespace {

std::string svg(const std::string& body,
                const std::string& attrs = R"~(width="100" height="100")~") {
  return R"~(<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" )~" +
         attrs + ">" + body + "</svg>";
}

double screen_area(const std::vector<Vec2>& p) {  // > 0: clockwise as seen (y down)
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

void expect_point(Vec2 p, double x, double y, double eps = 1e-9) {
  EXPECT_NEAR(p.x, x, eps);
  EXPECT_NEAR(p.y, y, eps);
}

}  // namespace

TEST(SvgReader, PolylineAndLineKeepTheirPointsAndDirection) {
  const Sketch s = read_sketch_svg(
      svg(R"~(<polyline points="10,10 20,30 40 50"/><line x1="1" y1="2" x2="3" y2="4"/>)~"));
  ASSERT_EQ(s.strokes.size(), 2u);
  EXPECT_FALSE(s.strokes[0].closed);
  ASSERT_EQ(s.strokes[0].points.size(), 3u);
  expect_point(s.strokes[0].points[2], 40, 50);
  expect_point(s.strokes[1].points[0], 1, 2);
  expect_point(s.strokes[1].points[1], 3, 4);
}

TEST(SvgReader, RectIsOrientedCounterClockwiseAsOutermost) {
  const Sketch s = read_sketch_svg(svg(R"~(<rect x="10" y="20" width="30" height="40"/>)~"));
  ASSERT_EQ(s.strokes.size(), 1u);
  const auto& p = s.strokes[0].points;
  ASSERT_EQ(p.size(), 4u);
  EXPECT_TRUE(s.strokes[0].closed);
  EXPECT_NEAR(screen_area(p), -1200, 1e-9);  // counter-clockwise on screen
  std::set<std::pair<double, double>> corners;
  for (Vec2 v : p) corners.insert({v.x, v.y});
  EXPECT_EQ(corners, (std::set<std::pair<double, double>>{{10, 20}, {40, 20}, {40, 60}, {10, 60}}));
}

TEST(SvgReader, NestedShapesAlternateOrientation) {
  const Sketch s = read_sketch_svg(svg(
      R"~(<circle cx="50" cy="50" r="40"/><circle cx="50" cy="50" r="20"/><ellipse cx="50" cy="50" rx="10" ry="5"/>)~"));
  ASSERT_EQ(s.strokes.size(), 3u);
  EXPECT_LT(screen_area(s.strokes[0].points), 0);  // outer: counter-clockwise
  EXPECT_GT(screen_area(s.strokes[1].points), 0);  // hole: clockwise
  EXPECT_LT(screen_area(s.strokes[2].points), 0);  // inside the hole: counter-clockwise
  for (Vec2 v : s.strokes[0].points) EXPECT_NEAR(norm(v - Vec2{50, 50}), 40, 1e-9);
  // Adaptive: chord error below 1e-4 of the viewport diagonal.
  const auto& c = s.strokes[0].points;
  const double chord = norm(c[1] - c[0]);
  EXPECT_LT(40 - std::sqrt(40 * 40 - chord * chord / 4), 1e-4 * std::hypot(100, 100) + 1e-12);
  EXPECT_NEAR(screen_area(s.strokes[2].points), -M_PI * 50, 0.5);
}

TEST(SvgReader, PathsKeepTheirDrawnDirection) {
  // A clockwise-drawn square path stays clockwise (prepare_sketch as drawn then rejects it).
  const Sketch s = read_sketch_svg(svg(R"~(<path d="M10 10 H 90 V 90 H 10 Z"/>)~"));
  ASSERT_EQ(s.strokes.size(), 1u);
  EXPECT_TRUE(s.strokes[0].closed);
  EXPECT_GT(screen_area(s.strokes[0].points), 0);
  PrepareOptions as_drawn;
  as_drawn.orient = PrepareOptions::Orient::AsDrawn;
  expect_error([&] { prepare_sketch(s, as_drawn); }, "outermost contour runs clockwise", 0);
}

TEST(SvgReader, PathCommandsAbsoluteAndRelative) {
  const Sketch s =
      read_sketch_svg(svg(R"~(<path d="M10,10 l10-5h5v5L40,40 m5,5 10,0 0,10 z M1 1 2 2"/>)~"));
  ASSERT_EQ(s.strokes.size(), 3u);
  const auto& a = s.strokes[0].points;
  ASSERT_EQ(a.size(), 5u);
  expect_point(a[1], 20, 5);
  expect_point(a[2], 25, 5);
  expect_point(a[3], 25, 10);
  expect_point(a[4], 40, 40);
  EXPECT_FALSE(s.strokes[0].closed);
  const auto& b = s.strokes[1].points;
  EXPECT_TRUE(s.strokes[1].closed);
  expect_point(b[0], 45, 45);
  expect_point(b[1], 55, 45);                  // implicit relative lineto after m
  expect_point(s.strokes[2].points[1], 2, 2);  // implicit absolute lineto after M
}

TEST(SvgReader, CurvesAreFlattenedOntoTheCurve) {
  // Cubic approximating nothing special: check end point and that points lie on the Bézier
  // hull; quadratic with T reflection; S reflection.
  const Sketch s = read_sketch_svg(svg(
      R"~(<path d="M0 0 C 0 50 100 50 100 0 S 200 -50 200 0"/><path d="M0 100 Q 50 0 100 100 T 200 100"/>)~",
      R"~(width="200" height="200")~"));
  ASSERT_EQ(s.strokes.size(), 2u);
  const auto& c = s.strokes[0].points;
  expect_point(c.back(), 200, 0);
  // Cubic at t = 0.5: (50, 37.5); some flattened point must be within tolerance of it.
  double best = 1e9;
  for (Vec2 v : c) best = std::min(best, norm(v - Vec2{50, 37.5}));
  EXPECT_LT(best, 1.5);
  // The reflected S control makes the second half the point reflection: (150, -37.5).
  best = 1e9;
  for (Vec2 v : c) best = std::min(best, norm(v - Vec2{150, -37.5}));
  EXPECT_LT(best, 1.5);
  const auto& q = s.strokes[1].points;
  expect_point(q.back(), 200, 100);
  // Quadratic apex at t=0.5: (50, 50); T reflects to (150, 150).
  best = 1e9;
  for (Vec2 v : q) best = std::min(best, norm(v - Vec2{150, 150}));
  EXPECT_LT(best, 1.5);
  for (std::size_t i = 1; i < q.size(); ++i) EXPECT_LT(norm(q[i] - q[i - 1]), 40);
}

TEST(SvgReader, ArcsGoThroughTheRightCentre) {
  // Half circle from (10,50) to (90,50), radius 40, sweep 1: passes (50,10) on screen.
  const Sketch s = read_sketch_svg(
      svg(R"~(<path d="M10 50 A 40 40 0 0 1 90 50"/><path d="M10 50 a40 40 0 0 0 80 0"/>)~"));
  const auto& a = s.strokes[0].points;
  expect_point(a.back(), 90, 50);
  for (Vec2 v : a) {
    EXPECT_NEAR(norm(v - Vec2{50, 50}), 40, 1e-9);
    EXPECT_LE(v.y, 50 + 1e-9);
  }
  for (Vec2 v : s.strokes[1].points) EXPECT_GE(v.y, 50 - 1e-9);  // sweep 0: the lower half
  // Radii too small are scaled up (F.6.6): still ends at the end point.
  const Sketch t = read_sketch_svg(svg(R"~(<path d="M10 50 A 1 1 0 0 1 90 50"/>)~"));
  expect_point(t.strokes[0].points.back(), 90, 50);
}

TEST(SvgReader, NestedTransformsCompose) {
  const Sketch s = read_sketch_svg(svg(
      R"~(<g transform="translate(10 20)"><g transform="scale(2)"><polyline transform="rotate(90)" points="1 0 2 0"/></g></g>
         <polyline transform="matrix(1 0 0 1 5 6) skewX(45)" points="0 1 0 2"/>
         <polyline transform="rotate(180 50 50)" points="0 0 10 0"/>)~"));
  ASSERT_EQ(s.strokes.size(), 3u);
  // rotate(90): (1,0) -> (0,1); scale 2 -> (0,2); translate -> (10,22).
  expect_point(s.strokes[0].points[0], 10, 22);
  expect_point(s.strokes[0].points[1], 10, 24);
  // skewX(45): (0,1) -> (1,1); then +(5,6).
  expect_point(s.strokes[1].points[0], 6, 7);
  expect_point(s.strokes[2].points[0], 100, 100);
  expect_point(s.strokes[2].points[1], 90, 100);
}

TEST(SvgReader, ViewBoxIsMappedOntoTheViewport) {
  // viewBox 0 0 10 20 into 100x100, xMidYMid meet: scale 5, centred horizontally (+25).
  const Sketch s = read_sketch_svg(svg(R"~(<polyline points="0 0 10 20"/>)~",
                                       R"~(width="100px" height="100" viewBox="0 0 10 20")~"));
  expect_point(s.strokes[0].points[0], 25, 0);
  expect_point(s.strokes[0].points[1], 75, 100);
  const Sketch n = read_sketch_svg(
      svg(R"~(<polyline points="0 0 10 20"/>)~",
          R"~(width="100" height="100" viewBox="0 0 10 20" preserveAspectRatio="none")~"));
  expect_point(n.strokes[0].points[1], 100, 100);
  const Sketch o = read_sketch_svg(svg(R"~(<polyline points="-5 -5 5 5"/>)~",
                                       R"~(width="1in" height="1in" viewBox="-5 -5 10 10")~"));
  expect_point(o.strokes[0].points[0], 0, 0);
  expect_point(o.strokes[0].points[1], 96, 96);
  // Without width/height the viewBox size is the viewport.
  const Sketch v =
      read_sketch_svg(svg(R"~(<polyline points="1 2 3 4"/>)~", R"~(viewBox="0 0 50 50")~"));
  expect_point(v.strokes[0].points[0], 1, 2);
  // A nested <svg> with its own viewport and viewBox.
  const Sketch w = read_sketch_svg(svg(
      R"~(<svg x="10" y="10" width="20" height="20" viewBox="0 0 2 2"><polyline points="0 0 1 1"/></svg>)~"));
  expect_point(w.strokes[0].points[1], 20, 20);
}

TEST(SvgReader, RoundedRectAndUse) {
  const Sketch s = read_sketch_svg(svg(
      R"~(<defs><rect id="r" x="0" y="0" width="40" height="20" rx="5"/></defs><use href="#r" x="10" y="10"/>)~"));
  ASSERT_EQ(s.strokes.size(), 1u);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  for (Vec2 v : s.strokes[0].points) {
    x0 = std::min(x0, v.x);
    x1 = std::max(x1, v.x);
    y0 = std::min(y0, v.y);
    y1 = std::max(y1, v.y);
  }
  EXPECT_NEAR(x0, 10, 1e-9);
  EXPECT_NEAR(x1, 50, 1e-9);
  EXPECT_NEAR(y0, 10, 1e-9);
  EXPECT_NEAR(y1, 30, 1e-9);
  // Area of a rounded rect: w h - (4 - pi) r^2.
  EXPECT_NEAR(-screen_area(s.strokes[0].points), 800 - (4 - M_PI) * 25, 0.5);
}

TEST(SvgReader, InkscapeStyleFileReadsAndPrepares) {
  const std::string text = R"~(<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">
<svg xmlns="http://www.w3.org/2000/svg" xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
     xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd" width="210mm" height="297mm" viewBox="0 0 210 297">
  <title>torus</title><metadata/><sodipodi:namedview id="nv"/>
  <g inkscape:label="Layer 1" inkscape:groupmode="layer">
    <circle cx="100" cy="100" r="80" style="fill:none;stroke:#000"/>
    <circle cx="100" cy="100" r="30"/>
    <rect x="0" y="0" width="5" height="5" style="display:none"/>
  </g>
</svg>)~";
  const Sketch s = read_sketch_svg(text);
  ASSERT_EQ(s.strokes.size(), 2u);
  // mm: 96/25.4 px per unit.
  double xmax = 0;
  for (Vec2 v : s.strokes[0].points) xmax = std::max(xmax, v.x);
  EXPECT_NEAR(xmax, 180 * 96 / 25.4, 1e-6);
  const PreparedSketch p = prepare_sketch(s);
  EXPECT_EQ(p.strokes.size(), 2u);
  EXPECT_TRUE(p.endpoints.empty());
}

TEST(SvgReader, Errors) {
  expect_error([] { read_sketch_svg("<svg><path d='M0 0 L"); }, "malformed SVG (XML) at line 1");
  expect_error([] { read_sketch_svg("<html/>"); }, "root element is <html>");
  expect_error([] { read_sketch_svg(svg("")); }, "the SVG has no strokes");
  expect_error([] { read_sketch_svg(svg(R"~(<rect width="10" height="10"/><text>hi</text>)~")); },
               "<text> is not supported", 1);
  expect_error([] { read_sketch_svg(svg(R"~(<image href="cat.png" width="10" height="10"/>)~")); },
               "references an external resource \"cat.png\"");
  expect_error([] { read_sketch_svg(svg(R"~(<use xlink:href="other.svg#a"/>)~")); },
               "external resource");
  expect_error(
      [] {
        read_sketch_svg(svg(R"~(<rect width="9" height="9" style="fill:url(http://x/y)"/>)~"));
      },
      "external resource");
  expect_error(
      [] {
        read_sketch_svg("<?xml-stylesheet href=\"s.css\"?>" + svg("<rect width='1' height='1'/>"));
      },
      "processing instruction");
  expect_error(
      [] {
        read_sketch_svg(R"~(<!DOCTYPE svg [<!ENTITY a "aaaa">]>)~" +
                        svg("<rect width='1' height='1'/>"));
      },
      "declares XML entities");
  expect_error([] { read_sketch_svg(svg(R"~(<path d="M0 0 L 10"/>)~")); },
               "bad path data: expected a number at character 9", 0);
  expect_error([] { read_sketch_svg(svg(R"~(<path d="M0 0 X 10"/>)~")); },
               "unknown path command 'X'");
  expect_error([] { read_sketch_svg(svg(R"~(<path d="M0 0 A 5 5 0 2 1 10 10"/>)~")); }, "arc flag");
  expect_error(
      [] {
        read_sketch_svg(svg(R"~(<g transform="rotate(1 2)"><rect width="1" height="1"/></g>)~"));
      },
      "bad transform");
  expect_error([] { read_sketch_svg(svg(R"~(<circle r="0"/>)~")); }, "zero or negative radius");
  expect_error([] { read_sketch_svg(svg(R"~(<rect width="0" height="5"/>)~")); },
               "zero or negative width");
  expect_error([] { read_sketch_svg(svg(R"~(<polygon points="1 2 3"/>)~")); },
               "odd number of coordinates");
  expect_error([] { read_sketch_svg(svg(R"~(<use href="#nope"/>)~")); }, "not in the file");
  expect_error([] { read_sketch_svg(svg(R"~(<g id="a"><use href="#a"/></g>)~")); }, "too deeply");
  expect_error(
      [] { read_sketch_svg(svg(R"~(<polyline points="0 0 1e300 0" transform="scale(1e10)"/>)~")); },
      "coordinate is infinite", 0);
  expect_error([] { read_sketch_svg(svg(R"~(<polyline points="0 0"/>)~")); }, "fewer than 2 points",
               0);
}

TEST(SvgReader, DeepNestingAndUseBombsAreRefusedQuickly) {
  std::string deep;
  for (int i = 0; i < 100000; ++i) deep += "<g>";
  for (int i = 0; i < 100000; ++i) deep += "</g>";
  expect_error([&] { read_sketch_svg(svg(deep)); }, "nested more than 200 deep");
  // Each level uses the previous one ten times: 10^12 elements if expanded.
  std::string bomb = R"~(<defs><g id="g0"><g/></g>)~";
  for (int i = 1; i <= 12; ++i) {
    bomb += "<g id=\"g" + std::to_string(i) + "\">";
    for (int j = 0; j < 10; ++j) bomb += "<use href=\"#g" + std::to_string(i - 1) + "\"/>";
    bomb += "</g>";
  }
  bomb += R"~(</defs><use href="#g12"/>)~";
  expect_error([&] { read_sketch_svg(svg(bomb)); }, "more than 200000 elements");
}

TEST(SvgReader, PathThatDrawsNothingIsReported) {
  expect_error([] { read_sketch_svg(svg(R"~(<path d="M 240 240"/>)~")); }, "fewer than 2 points",
               0);
  // A lone moveto next to a drawn subpath is ignored, as a browser does.
  const Sketch s = read_sketch_svg(svg(R"~(<path d="M 5 5 M 10 10 L 20 20"/>)~"));
  ASSERT_EQ(s.strokes.size(), 1u);
  EXPECT_EQ(s.strokes[0].points.size(), 2u);
}
