// SPDX-License-Identifier: GPL-3.0-or-later
// prepare_sketch: frame, resampling, snapping exactness, orientation and geometry errors.
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"

using namespace smoothsketch;
using sketch_test::expect_error;

namespace {

Stroke circle(double cx, double cy, double r, int n, bool ccw_seen) {
  Stroke s;
  s.closed = true;
  for (int i = 0; i < n; ++i) {
    const double a = 2 * M_PI * i / n * (ccw_seen ? -1 : 1);  // screen y is down
    s.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a)});
  }
  return s;
}

Stroke line(Vec2 a, Vec2 b, int n = 20) {
  Stroke s;
  for (int i = 0; i <= n; ++i) s.points.push_back(a + (double(i) / n) * (b - a));
  return s;
}

PrepareOptions as_drawn() {
  PrepareOptions o;
  o.orient = PrepareOptions::Orient::AsDrawn;
  return o;
}

double area(const std::vector<Vec2>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) a += cross(p[i], p[(i + 1) % p.size()]);
  return a / 2;
}

}  // namespace

TEST(Frame, RoundTripAndFit) {
  Sketch s;
  s.strokes.push_back(circle(400, 300, 100, 64, true));
  const PreparedSketch p = prepare_sketch(s);
  EXPECT_DOUBLE_EQ(p.frame.scale, 2.0 / 200);
  EXPECT_NEAR(p.frame.cx, 400, 1e-9);
  EXPECT_NEAR(p.frame.cy, 300, 1e-9);
  const Vec2 q{123.5, 456.25};
  const Vec2 r = p.frame.to_screen(p.frame.to_world(q));
  EXPECT_NEAR(r.x, q.x, 1e-12);
  EXPECT_NEAR(r.y, q.y, 1e-12);
  // y flips: the top of the screen is world +y.
  EXPECT_GT(p.frame.to_world({400, 200}).y, 0.99);
  const Vec3 o = p.frame.to_output({1, 0.5, 0.25});
  EXPECT_NEAR(o[0], 500, 1e-9);
  EXPECT_NEAR(o[1], 0.5 * 100 - 300, 1e-9);  // output y = -y_screen
  EXPECT_NEAR(o[2], 25, 1e-9);
  double xmax = -1, ymax = -1;
  for (Vec2 v : p.strokes[0].points) {
    xmax = std::max(xmax, std::fabs(v.x));
    ymax = std::max(ymax, std::fabs(v.y));
  }
  EXPECT_LE(xmax, 1.0 + 1e-9);
  EXPECT_GT(xmax, 0.98);
  EXPECT_GT(ymax, 0.98);
}

TEST(Prepare, ResamplesUniformlyAndKeepsClosedStrokesClosed) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 1, 5000, true));
  const PreparedSketch p = prepare_sketch(s);
  const auto& pts = p.strokes[0].points;
  EXPECT_TRUE(p.strokes[0].closed);
  EXPECT_NE(pts.front(), pts.back());
  // Circumference 2*pi at spacing 0.02: about 315 points.
  EXPECT_NEAR(static_cast<double>(pts.size()), 2 * M_PI / 0.02, 3);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double d = norm(pts[(i + 1) % pts.size()] - pts[i]);
    EXPECT_NEAR(d, 0.02, 0.002);
  }
  EXPECT_GT(area(pts), 0);  // counter-clockwise in the world frame
}

TEST(Prepare, SmallClosedStrokeKeepsAtLeastTwelvePoints) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 64, true));
  s.strokes.push_back(circle(50, 0, 1, 8, true));  // tiny, in front (nested counter-clockwise)
  const PreparedSketch p = prepare_sketch(s);
  EXPECT_GE(p.strokes[1].points.size(), 12u);
}

TEST(Prepare, DuplicatePointsAreRemoved) {
  Sketch s;
  Stroke c = circle(0, 0, 10, 40, true);
  Stroke d;
  d.closed = true;
  for (Vec2 v : c.points) d.points.insert(d.points.end(), {v, v, v});
  d.points.push_back(d.points.front());
  s.strokes.push_back(d);
  const PreparedSketch p = prepare_sketch(s);
  const auto& pts = p.strokes[0].points;
  for (std::size_t i = 0; i < pts.size(); ++i)
    EXPECT_GT(norm(pts[(i + 1) % pts.size()] - pts[i]), 1e-3);
}

TEST(Prepare, TJunctionSnapsExactlyOntoAnInsertedOccluderVertex) {
  // A counter-clockwise circle and a stem that starts outside... ends just short of it
  // (gap of 0.3 % of the diagonal) coming from its right (outside).
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 200, true));
  // The stem runs from outside toward the circle: its end must be an E-T with the stem on
  // the occluder's right (outside a ccw circle).
  s.strokes.push_back(line({0, -160}, {0, -100.7}));
  PreparedSketch p;
  ASSERT_NO_THROW(p = prepare_sketch(s));
  ASSERT_EQ(p.endpoints.size(), 2u);
  const Endpoint& start = p.endpoints[0];
  const Endpoint& end = p.endpoints[1];
  EXPECT_TRUE(start.is_start);
  EXPECT_EQ(start.kind, EndpointKind::Cusp);
  EXPECT_EQ(end.kind, EndpointKind::TJunction);
  EXPECT_EQ(end.occluder, 0);
  ASSERT_GE(end.occluder_point, 0);
  const Vec2 on_occluder = p.strokes[0].points[end.occluder_point];
  EXPECT_EQ(on_occluder, p.strokes[1].points.back());  // exactly
  EXPECT_EQ(end.position, on_occluder);
  const Vec2 top = p.frame.to_world({0, -100});
  EXPECT_NEAR(end.position.x, top.x, 1e-9);
  EXPECT_NEAR(end.position.y, top.y, 2e-3);
  // The stem runs down the screen: world direction (0, -1).
  EXPECT_NEAR(end.tangent.x, 0, 1e-6);
  EXPECT_NEAR(end.tangent.y, -1, 1e-6);
}

TEST(Prepare, OvershootingStemIsTrimmedAtTheOccluder) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 200, true));
  s.strokes.push_back(line({0, -160}, {0, -99}));  // ends 1 unit inside the circle
  const PreparedSketch p = prepare_sketch(s);
  const Endpoint& end = p.endpoints[1];
  ASSERT_EQ(end.kind, EndpointKind::TJunction);
  EXPECT_EQ(p.strokes[0].points[end.occluder_point], p.strokes[1].points.back());
  // The trimmed end lies on the circle, not inside it.
  const Vec2 screen = p.frame.to_screen(end.position);
  EXPECT_NEAR(screen.y, -100, 0.05);
}

TEST(Prepare, EndBesideAParallelStrokeIsACusp) {
  // Two parallel lines 0.5 % of the diagonal apart, both ending at x = 100: the end lies
  // beside the other stroke, not in front of it.
  Sketch s;
  s.strokes.push_back(circle(0, 0, 300, 200, true));
  s.strokes.push_back(line({-100, 0}, {100, 0}));
  s.strokes.push_back(line({-150, 3}, {100, 3}));
  // Strokes 1 and 2 would also touch end to end at x=100 if closer; 3 units apart is < tol
  // (tol = 1 % of ~850) so their ends touch: the end-to-end rule applies first.
  expect_error([&] { prepare_sketch(s, as_drawn()); }, "directions disagree");
  s.strokes[2] = line({100, 3}, {-150, 3});  // reversed: still a corner, not a smooth join
  expect_error([&] { prepare_sketch(s, as_drawn()); }, "at a corner");
  s.strokes[2] = line({-150, 3}, {60, 3});  // ends well away from stroke 1's end
  PreparedSketch p;
  ASSERT_NO_THROW(p = prepare_sketch(s));
  for (const Endpoint& e : p.endpoints)
    EXPECT_EQ(e.kind, EndpointKind::Cusp) << e.stroke << " " << e.is_start;
}

TEST(Prepare, StrokesContinuingEachOtherAreJoined) {
  Sketch s;
  s.strokes.push_back(line({0, 0}, {100, 0}));
  s.strokes.push_back(line({100.5, 0}, {200, 0}));
  const PreparedSketch p = prepare_sketch(s);
  ASSERT_EQ(p.strokes.size(), 1u);
  EXPECT_EQ(p.endpoints.size(), 2u);
  EXPECT_EQ(p.source_stroke, std::vector<int>{0});
}

TEST(Prepare, OrientationChecksAndAuto) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 64, false));  // clockwise outer
  expect_error([&] { prepare_sketch(s, as_drawn()); }, "outermost contour runs clockwise", 0);
  PrepareOptions o;
  s.strokes.push_back(circle(0, 0, 40, 64, false));  // hole: clockwise is right
  s.strokes.push_back(circle(0, 0, 20, 64, false));  // in front, inside the hole: ccw
  const PreparedSketch p = prepare_sketch(s, o);
  EXPECT_GT(area(p.strokes[0].points), 0);
  EXPECT_LT(area(p.strokes[1].points), 0);
  EXPECT_GT(area(p.strokes[2].points), 0);
  // As drawn, a torus (ccw outer + cw hole) is accepted unchanged.
  Sketch torus;
  torus.strokes = {circle(0, 0, 100, 64, true), circle(0, 0, 40, 64, false)};
  const PreparedSketch t = prepare_sketch(torus);
  EXPECT_LT(area(t.strokes[1].points), 0);
}

TEST(Prepare, TStemOnTheOccludersLeftIsRejected) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 200, true));
  s.strokes.push_back(line({0, -40}, {0, -99.5}));  // from inside: on the circle's left
  expect_error([&] { prepare_sketch(s); }, "the stem lies on the left of stroke 0", 1);
}

TEST(Prepare, GeometryErrors) {
  Sketch cross;
  cross.strokes = {circle(0, 0, 100, 64, true), line({-50, -120}, {-50, 120})};
  expect_error([&] { prepare_sketch(cross); }, "crosses stroke 1 without a T-junction", 0);
  Sketch fig8;
  Stroke f;
  f.closed = true;
  for (int i = 0; i < 80; ++i) {
    const double a = 2 * M_PI * i / 80;
    f.points.push_back({100 * std::sin(a), 50 * std::sin(2 * a)});
  }
  fig8.strokes = {f};
  expect_error([&] { prepare_sketch(fig8); }, "closed stroke crosses itself", 0);
  Sketch z;
  z.strokes = {circle(0, 0, 100, 64, true), Stroke{{{5, 5}, {5, 5}, {5, 5}}, false}};
  expect_error([&] { prepare_sketch(z); }, "zero-length stroke", 1);
  Sketch flat;
  flat.strokes = {Stroke{{{0, 0}, {10, 0}, {20, 0}}, true}};
  expect_error([&] { prepare_sketch(flat); }, "closed stroke has zero area", 0);
  Sketch overlap;
  overlap.strokes = {circle(0, 0, 100, 64, true), line({-300, 200}, {300, 200}),
                     line({-200, 200}, {250, 200})};
  expect_error([&] { prepare_sketch(overlap); }, "along a segment");
}

TEST(Prepare, LimitsAreEnforced) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 64, true));
  PrepareOptions o;
  o.max_points_per_stroke = 10;
  expect_error([&] { prepare_sketch(s, o); }, "more than the limit of 10", 0);
  o = {};
  o.max_strokes = 0;
  expect_error([&] { prepare_sketch(s, o); }, "strokes, more than the limit");
  o = {};
  o.max_prepared_points = 50;
  expect_error([&] { prepare_sketch(s, o); }, "resampling would give more than 50");
}

TEST(Prepare, MillionPointStrokeIsDecimated) {
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 1000000, true));
  const PreparedSketch p = prepare_sketch(s);
  EXPECT_NEAR(static_cast<double>(p.strokes[0].points.size()), 2 * M_PI / 0.02, 3);
}

TEST(Prepare, ExtremeScalesGiveTheSameWorldDrawing) {
  for (double scale : {1e-300, 1e-250, 1e-3, 1.0, 1e3, 1e11}) {
    Sketch s;
    Stroke c = circle(0, 0, 1, 64, true);
    for (Vec2& v : c.points) v = scale * v;
    s.strokes.push_back(c);
    const PreparedSketch p = prepare_sketch(s);
    EXPECT_NEAR(area(p.strokes[0].points), M_PI, 0.01) << scale;
  }
}

TEST(Prepare, ChainsOfTouchingStrokesJoinAndCyclesClose) {
  // Four arcs of one counter-clockwise circle, listed out of order, ends nearly touching.
  Stroke c = circle(0, 0, 100, 200, true);
  Sketch s;
  for (int q : {2, 0, 3, 1}) {
    Stroke a;
    for (int i = q * 50; i <= q * 50 + 50; ++i) a.points.push_back(c.points[i % 200]);
    s.strokes.push_back(a);
  }
  PreparedSketch p;
  ASSERT_NO_THROW(p = prepare_sketch(s));
  ASSERT_EQ(p.strokes.size(), 1u);
  EXPECT_TRUE(p.strokes[0].closed);
  EXPECT_TRUE(p.endpoints.empty());
  EXPECT_NEAR(area(p.strokes[0].points), M_PI, 0.01);
  // An open chain: two collinear pieces plus a third continuing them.
  Sketch t;
  t.strokes = {circle(0, 0, 300, 100, true), line({-100, 0}, {0, 0}), line({100.4, 0}, {200, 0}),
               line({0.3, 0}, {100, 0})};
  ASSERT_NO_THROW(p = prepare_sketch(t));
  ASSERT_EQ(p.strokes.size(), 2u);
  EXPECT_EQ(p.source_stroke, (std::vector<int>{0, 1}));
  EXPECT_EQ(p.endpoints.size(), 2u);
}

TEST(Prepare, EndBesideItsOwnStrokeIsACuspEndRunningIntoItIsAT) {
  // A hairpin: right along y = 0, a tight turn, back along y = -4 (screen, above), ending
  // beside the first leg (4 px < tol, far along the stroke): a cusp, not a T.
  Sketch s;
  s.strokes.push_back(circle(150, 0, 400, 200, true));
  Stroke h;
  for (int i = 0; i <= 60; ++i) h.points.push_back({5.0 * i, 0});
  for (int i = 1; i < 8; ++i) {
    const double a = M_PI / 2 - M_PI * i / 8;
    h.points.push_back({300 + 2 * std::cos(a), -2 - 2 * std::sin(a) + 0.0});
  }
  for (int i = 0; i <= 40; ++i) h.points.push_back({300 - 5.0 * i, -4});
  s.strokes.push_back(h);
  PreparedSketch p;
  ASSERT_NO_THROW(p = prepare_sketch(s));
  ASSERT_EQ(p.endpoints.size(), 2u);
  EXPECT_EQ(p.endpoints[0].kind, EndpointKind::Cusp);
  EXPECT_EQ(p.endpoints[1].kind, EndpointKind::Cusp);
  // A loop below the first leg (screen y > 0, the leg's right side in the world frame) whose
  // end comes back head-on to 3 px from the first leg: a T on its own stroke.
  Stroke b;
  for (int i = 0; i <= 60; ++i) b.points.push_back({5.0 * i, 0});
  for (int i = 1; i <= 60; ++i) {
    const double t = (M_PI - 0.03) * i / 60;
    b.points.push_back({200 + 100 * std::cos(t), 100 * std::sin(t)});
  }
  s.strokes[1] = b;
  ASSERT_NO_THROW(p = prepare_sketch(s));
  ASSERT_EQ(p.endpoints.size(), 2u);
  EXPECT_EQ(p.endpoints[0].kind, EndpointKind::Cusp);
  EXPECT_EQ(p.endpoints[1].kind, EndpointKind::TJunction);
  EXPECT_EQ(p.endpoints[1].occluder, 1);
  EXPECT_EQ(p.strokes[1].points[p.endpoints[1].occluder_point], p.strokes[1].points.back());
  EXPECT_NEAR(p.frame.to_screen(p.endpoints[1].position).y, 0, 1e-6);
  // Mirrored (loop above, on the leg's left): the same T, reported on the wrong side as drawn,
  // and reversed (so that the stem is on the occluder's right) by default.
  for (Vec2& v : s.strokes[1].points) v.y = -v.y;
  expect_error([&] { prepare_sketch(s, as_drawn()); }, "the stem lies on the left of stroke 1", 1);
  ASSERT_NO_THROW(p = prepare_sketch(s));
  EXPECT_EQ(stroke_changes(p).reversed, std::vector<int>{1});
  EXPECT_EQ(p.endpoints[0].kind, EndpointKind::TJunction);
}

TEST(Prepare, NonFiniteOrHugeCoordinatesFromCodeAreRefused) {
  // Sketches built in code skip the readers; prepare_sketch checks again.
  Sketch s;
  s.strokes.push_back(circle(0, 0, 100, 64, true));
  s.strokes[0].points[5].y = NAN;
  expect_error([&] { prepare_sketch(s); }, "point 5: coordinate is NaN", 0);
  s.strokes[0].points[5].y = 1e300;
  try {
    prepare_sketch(s);
    ADD_FAILURE();
  } catch (const LimitError& e) {
    EXPECT_NE(std::string(e.what()).find("coordinate is too large"), std::string::npos);
  }
}

TEST(Prepare, OpenStrokeReturningToItsStartCloses) {
  // A square drawn as an open stroke that ends where it began (a corner join).
  Sketch s;
  Stroke sq;
  for (Vec2 c : {Vec2{0, 0}, Vec2{0, 100}, Vec2{100, 100}, Vec2{100, 0}}) sq.points.push_back(c);
  sq.points.push_back({0, 0.5});
  s.strokes.push_back(sq);  // counter-clockwise on screen: (0,0) down to (0,100), right, up
  const PreparedSketch p = prepare_sketch(s);
  ASSERT_EQ(p.strokes.size(), 1u);
  EXPECT_TRUE(p.strokes[0].closed);
  EXPECT_TRUE(p.endpoints.empty());
  EXPECT_GT(area(p.strokes[0].points), 3.5);
}

TEST(Prepare, GeometryErrorsNameTheNearestDrawnPoint) {
  Sketch s;
  s.strokes = {circle(0, 0, 100, 64, true), line({-50, -120}, {-50, 120}, 24)};
  try {
    prepare_sketch(s);
    ADD_FAILURE();
  } catch (const Error& e) {
    ASSERT_EQ(e.stroke(), 0);
    ASSERT_GE(e.point(), 0);
    // The circle crosses x = -50 at y = +-86.6: the named point is next to a crossing.
    const Vec2 q = s.strokes[0].points[e.point()];
    EXPECT_NEAR(q.x, -50, 6);
    EXPECT_NEAR(std::fabs(q.y), 86.6, 6);
  }
}
